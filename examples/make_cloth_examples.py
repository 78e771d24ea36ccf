#!/usr/bin/env python3
"""Generate the cloth examples of Overunder (after the paper's Table 1 and Figure 3).

    python3 examples/make_cloth_examples.py [OUTDIR]

Writes spiral.ovu, napkin.ovu (folded twice, into quarters), napkin-half.ovu, scarf.ovu, ribbon.ovu, tie.ovu
and cards.ovu. Every cloth lies in a valid layered state: folds are sharp (the two sides share the fold-line
vertices, which sit midway in height), and a piece folded over another lies a cloth thickness above it.
The output is deterministic.
"""

import json
import math
import os
import sys

T = 0.02  # cloth thickness, scene units


def write(path, objects):
    scene = {"format": "overunder-scene", "version": 1, "objects": objects}
    with open(path, "w") as f:
        json.dump(scene, f, indent=None, separators=(",", ":"))
        f.write("\n")


def cloth(ident, name, color, vertices, faces, thickness=T):
    return {"kind": "cloth", "id": ident, "name": name, "color": color, "thickness": thickness,
            "vertices": [[round(c, 9) for c in v] for v in vertices], "faces": faces}


def grid_faces(cols, rows, index):
    """Two triangles per cell of a cols x rows vertex grid, counterclockwise in material coordinates."""
    faces = []
    for i in range(cols - 1):
        for j in range(rows - 1):
            a, b, c, d = index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)
            faces += [[a, b, c], [a, c, d]]
    return faces


# ---------------------------------------------------------------------------------------------------------
# Napkins: a square folded along lines; each fold reflects one side over the other, on top.

INSET = 2 * T  # the grid line each side of a fold line where folds nest


def napkin(n, folds):
    """A square [0, 2]^2 with n x n vertices, folded along vertical/horizontal lines in turn.

    folds: list of ("x" | "y", position): the part beyond the position is reflected onto the part before it
    and laid on top. Returns vertices (x, y, z) and faces."""
    # Where folds will nest (every fold after the first folds a stack), the grid has one more line each side
    # of the fold line, INSET from it: the layers stay flat up to it and turn there, so that a fold
    # wrapping round another clears it.
    lines = [[2.0 * i / (n - 1) for i in range(n)] for _ in range(2)]
    for axis, at in folds[1:]:
        k = 0 if axis == "x" else 1
        lines[k] = sorted(set(lines[k] + [at - INSET, at + INSET]))
    pts = [[x, y] for x in lines[0] for y in lines[1]]
    level = [0.0] * len(pts)  # in layers: 0 is the bottom
    stacks = 1
    for axis, at in folds:
        k = 0 if axis == "x" else 1
        # Where a stack of layers is folded, the fold of layer L (0 the bottom) joins it to layer
        # 2 * stacks - 1 - L and wraps round the folds of the layers above it: its crease lies outside
        # theirs, two thicknesses further out for each, so that its sides clear the inner crease by a
        # thickness (nested folds; two creases at one point would be cloth through cloth).
        crease = [abs(p[k] - at) <= 1e-12 for p in pts]
        for p, v in zip(pts, range(len(pts))):
            if crease[v]:
                p[k] = at + 2 * T * (stacks - 1 - level[v])
                level[v] = stacks - 0.5 if stacks > 0 else 0
            elif p[k] > at:
                p[k] = 2 * at - p[k]
                level[v] = 2 * stacks - 1 - level[v]
        stacks *= 2
    # Fold-line vertices: midway between the layers they join.
    verts = [[p[0], p[1], T / 2 + T * lv] for p, lv in zip(pts, level)]
    rows = len(lines[1])
    faces = grid_faces(len(lines[0]), rows, lambda i, j: i * rows + j)
    return verts, faces


def fold_line_levels(n, folds):
    return napkin(n, folds)


# ---------------------------------------------------------------------------------------------------------
# Folded strips: a strip of paper folded along crease lines; each fold turns it and lays it on top.

def reflect_matrix(point, angle):
    c, s = math.cos(2 * angle), math.sin(2 * angle)
    px, py = point
    # Reflection across the line through `point` at `angle`: x' = R (x - p) + p.
    return [[c, s, px - c * px - s * py], [s, -c, py - s * px + c * py], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, p):
    return [m[0][0] * p[0] + m[0][1] * p[1] + m[0][2], m[1][0] * p[0] + m[1][1] * p[1] + m[1][2]]


def convex_overlap(a, b):
    """Separating-axis test for two convex polygons given counterclockwise or clockwise."""
    for poly in (a, b):
        for i in range(len(poly)):
            p, q = poly[i], poly[(i + 1) % len(poly)]
            nx, ny = q[1] - p[1], p[0] - q[0]
            pa = [nx * x + ny * y for x, y in a]
            pb = [nx * x + ny * y for x, y in b]
            if max(pa) <= min(pb) + 1e-9 or max(pb) <= min(pa) + 1e-9:
                return False
    return True


def folded_strip(width, panels, rows, cols_per_panel):
    """panels: list of (length along the axis, crease angle in degrees at its far end or None for the last).

    Each crease goes through the strip's mid line at the given angle to the axis; the strip beyond it is
    reflected across it and laid on top of whatever it covers."""
    creases = []  # (x at mid line, angle)
    x = 0.0
    for length, angle in panels:
        x += length
        if angle is not None:
            creases.append((x, math.radians(angle)))
    total = x

    def crease_x(k, y):
        if k < 0:
            return 0.0
        if k >= len(creases):
            return total
        cx, a = creases[k]
        return cx + (y - width / 2) * math.cos(a) / math.sin(a)

    columns = []  # (panel, list of material points per row)
    for k in range(len(panels)):
        for i in range(cols_per_panel + (1 if k == len(panels) - 1 else 0)):
            u = i / cols_per_panel
            col = []
            for j in range(rows):
                y = width * j / (rows - 1)
                col.append([(1 - u) * crease_x(k - 1, y) + u * crease_x(k, y), y])
            columns.append((k, i == 0 and k > 0, col))
    # Panel transforms.
    mats = [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]]
    for cx, a in creases:
        mats.append(matmul(mats[-1], reflect_matrix((cx, width / 2), a)))
    # Panel outlines in the world, for the stacking levels.
    outlines = []
    for k in range(len(panels)):
        quad = [[crease_x(k - 1, 0), 0], [crease_x(k, 0), 0], [crease_x(k, width), width],
                [crease_x(k - 1, width), width]]
        outlines.append([apply(mats[k], p) for p in quad])
    level = []
    for k in range(len(panels)):
        below = [level[j] for j in range(k) if convex_overlap(outlines[k], outlines[j])]
        level.append(max(below) + 1 if below else 0)
    verts = []
    for k, on_crease, col in columns:
        for p in col:
            w = apply(mats[k], p)
            lv = (level[k] + level[k - 1]) / 2 if on_crease else level[k]
            verts.append([w[0], w[1], T / 2 + T * lv])
    faces = grid_faces(len(columns), rows, lambda i, j: i * rows + j)
    return verts, faces


# ---------------------------------------------------------------------------------------------------------
# A strip wound in a flat spiral, rising one thickness per lap: it overlaps itself without folding.

def spiral(turns, r0, pitch, width, cols, rows):
    verts = []
    total = 2 * math.pi * turns
    for i in range(cols):
        th = total * i / (cols - 1)
        r = r0 + pitch * th / (2 * math.pi)
        cx, cy = r * math.cos(th), r * math.sin(th)
        nx, ny = math.cos(th), math.sin(th)
        z = T / 2 + T * th / (2 * math.pi) * 1.5
        for j in range(rows):
            off = width * (j / (rows - 1) - 0.5)
            verts.append([cx + off * nx, cy + off * ny, z])
    faces = grid_faces(cols, rows, lambda i, j: i * rows + j)
    # Winding counterclockwise with the offset outward gives clockwise triangles: flip them face up.
    faces = [[a, c, b] for a, b, c in faces]
    return verts, faces


# ---------------------------------------------------------------------------------------------------------
# Three cards in a cycle: A over B over C over A. Each card is a gentle ramp, low at its tail, high at its
# head, and each head rests on the next card's tail.

def cards():
    objects = []
    colors = ["#d1495b", "#edae49", "#00798c"]
    r = 1.0
    corners = [[r * math.cos(math.radians(90 + 120 * i)), r * math.sin(math.radians(90 + 120 * i))]
               for i in range(3)]
    length_extra, width = 0.35, 0.4
    cols, rows = 7, 3
    for i in range(3):
        a, b = corners[i], corners[(i + 1) % 3]
        dx, dy = b[0] - a[0], b[1] - a[1]
        ln = math.hypot(dx, dy)
        ux, uy = dx / ln, dy / ln
        nx, ny = -uy, ux
        verts = []
        for c in range(cols):
            s = -length_extra + (ln + 2 * length_extra) * c / (cols - 1)
            z = T / 2 + 2 * T * c / (cols - 1)
            for j in range(rows):
                w = width * (j / (rows - 1) - 0.5)
                verts.append([a[0] + s * ux + w * nx, a[1] + s * uy + w * ny, z])
        faces = grid_faces(cols, rows, lambda c, j: c * rows + j)
        objects.append(cloth("card-" + "abc"[i], "Card " + "ABC"[i], colors[i], verts, faces))
    return objects


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    v, f = spiral(turns=2.2, r0=0.8, pitch=0.5, width=1.2, cols=71, rows=3)
    write(os.path.join(out, "spiral.ovu"), [cloth("spiral", "Spiral strip", "#3d7ea6", v, f)])
    v, f = napkin(13, [("x", 1.0), ("y", 1.0)])
    write(os.path.join(out, "napkin.ovu"), [cloth("napkin", "Napkin folded twice", "#c0392b", v, f)])
    v, f = napkin(13, [("x", 1.0)])
    write(os.path.join(out, "napkin-half.ovu"), [cloth("napkin", "Napkin folded in half", "#c0392b", v, f)])
    # Folded strips: (panel length, crease angle at its end).
    scarf = [(1.0, 45), (0.9, -50), (1.1, 60), (0.9, -45), (1.2, 50), (1.0, None)]
    v, f = folded_strip(0.4, scarf, 3, 5)
    write(os.path.join(out, "scarf.ovu"), [cloth("scarf", "Scarf", "#8e44ad", v, f)])
    ribbon = [(1.0, 45), (0.8, 45), (0.8, 45), (0.7, -50), (0.9, 45), (0.8, 45), (0.9, -45), (0.7, 55),
              (1.0, None)]
    v, f = folded_strip(0.3, ribbon, 3, 6)
    write(os.path.join(out, "ribbon.ovu"), [cloth("ribbon", "Ribbon", "#16a085", v, f)])
    tie = [(1.0, 45), (0.7, 45), (0.7, 45), (0.7, 45), (0.6, -60), (0.8, 45), (0.7, 45), (0.8, -45),
           (0.7, 50), (0.7, 45), (1.2, None)]
    v, f = folded_strip(0.35, tie, 3, 4)
    write(os.path.join(out, "tie.ovu"), [cloth("tie", "Tie", "#2c3e50", v, f)])
    write(os.path.join(out, "cards.ovu"), cards())


if __name__ == "__main__":
    main()
