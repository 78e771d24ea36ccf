#!/usr/bin/env python3
"""Generate the knot examples of Overunder (examples/*.ovu) from knot diagrams.

Each example is a set of plane curves (the projection of the knot) with a rule that decides, at every crossing,
which strand is on top. The ropes are then laid on the ground as a physical rope would lie: every sphere of an
under-strand at z = r, an over-strand lifted to just above 3r where it passes over another, with smooth ramps
down to the ground on both sides. The script checks what it writes: the number of crossings, no two spheres
interpenetrating, and no overlap of the projected tubes except at the crossings (one two-layer region per
crossing). Run it from anywhere: python3 examples/make_examples.py
"""

import json
import math
import os
import sys

RADIUS = 0.5
SPACING = 0.5 * RADIUS  # sphere spacing along the rope
LIFT = 2.0 * RADIUS * 1.002  # an over-strand rests on the under-strand, a hair above touching
RAMP = 4.0 * RADIUS  # arc length over which a strand comes down to the ground
HERE = os.path.dirname(os.path.abspath(__file__))


def sample(f, t0, t1, n):
    return [f(t0 + (t1 - t0) * k / n) for k in range(n + 1)]


def resample(points, closed, spacing):
    """Points at an even spacing along a plane polyline (the last one kept for an open polyline)."""
    pts = list(points)
    if closed:
        pts = pts + [pts[0]]
    s = [0.0]
    for a, b in zip(pts, pts[1:]):
        s.append(s[-1] + math.dist(a, b))
    total = s[-1]
    segments = max(1, round(total / spacing))
    step = total / segments
    count = segments if closed else segments + 1
    out, seg = [], 0
    for k in range(count):
        target = min(step * k, total)
        while seg + 2 < len(s) and s[seg + 1] < target:
            seg += 1
        length = s[seg + 1] - s[seg]
        t = 0.0 if length == 0 else min(1.0, max(0.0, (target - s[seg]) / length))
        a, b = pts[seg], pts[seg + 1]
        out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


class Strand:
    def __init__(self, points2d, closed, height=None):
        self.p = resample(points2d, closed, SPACING)
        self.closed = closed
        self.height = height  # optional function of the arc parameter in [0, 1): the 3D curve's z
        n = len(self.p)
        self.segments = n if closed else n - 1
        self.arc = [SPACING * i for i in range(n)]
        self.length = SPACING * self.segments

    def seg(self, i):
        return self.p[i], self.p[(i + 1) % len(self.p)]

    def arc_distance(self, a, b):
        d = abs(a - b)
        return min(d, self.length - d) if self.closed else d


def intersect(p, q, r, s):
    """Parameters (t, u) where segment p-q meets segment r-s, or None."""
    d1 = (q[0] - p[0], q[1] - p[1])
    d2 = (s[0] - r[0], s[1] - r[1])
    den = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(den) < 1e-14:
        return None
    w = (r[0] - p[0], r[1] - p[1])
    t = (w[0] * d2[1] - w[1] * d2[0]) / den
    u = (w[0] * d1[1] - w[1] * d1[0]) / den
    if 0.0 <= t < 1.0 and 0.0 <= u < 1.0:
        return t, u
    return None


def crossings(strands):
    """Every crossing of the projection: (strand a, arc a, strand b, arc b, sine of the crossing angle)."""
    found = []
    for a, sa in enumerate(strands):
        for b in range(a, len(strands)):
            sb = strands[b]
            for i in range(sa.segments):
                p, q = sa.seg(i)
                for j in range(sb.segments if b != a else sa.segments):
                    if b == a and (j <= i + 1 or (sa.closed and i == 0 and j == sa.segments - 1)):
                        continue
                    r, s = sb.seg(j)
                    hit = intersect(p, q, r, s)
                    if hit is None:
                        continue
                    t, u = hit
                    d1 = (q[0] - p[0], q[1] - p[1])
                    d2 = (s[0] - r[0], s[1] - r[1])
                    sine = abs(d1[0] * d2[1] - d1[1] * d2[0]) / (math.hypot(*d1) * math.hypot(*d2))
                    found.append((a, sa.arc[i] + t * SPACING, b, sb.arc[j] + u * SPACING, sine))
    return found


def over_by_height(strands, c):
    """The strand of the 3D curve that is higher at the crossing is on top."""
    a, sa_arc, b, sb_arc, _ = c
    za = strands[a].height(sa_arc / strands[a].length)
    zb = strands[b].height(sb_arc / strands[b].length)
    return za > zb


def over_alternating(strands, found):
    """An alternating diagram: along every strand the crossings go over, under, over, ..."""
    passes = []  # (strand, arc, crossing index, is first end)
    for k, (a, sa, b, sb, _) in enumerate(found):
        passes.append((a, sa, k, True))
        passes.append((b, sb, k, False))
    passes.sort()
    state = {}  # crossing -> is the first end over
    by_strand = {}
    for p in passes:
        by_strand.setdefault(p[0], []).append(p)
    pending = list(by_strand.keys())
    first = True
    while pending:
        strand = pending.pop(0)
        seq = by_strand[strand]
        anchor = next((i for i, p in enumerate(seq) if p[2] in state), None)
        if anchor is None:
            if not first:
                pending.append(strand)
                continue
            anchor, over = 0, True
        else:
            k = seq[anchor][2]
            over = state[k] if seq[anchor][3] else not state[k]
        first = False
        for step in range(len(seq)):
            i = (anchor + step) % len(seq)
            strand_over = over if step % 2 == 0 else not over
            k, is_first = seq[i][2], seq[i][3]
            value = strand_over if is_first else not strand_over
            if k in state and state[k] != value:
                sys.exit("the diagram cannot be made alternating")
            state[k] = value
    return [state[k] for k in range(len(found))]


def lay(strands, found, over_first):
    """z of every sphere: r on the ground, lifted to 3r where the strand passes over another."""
    plateaus = [[] for _ in strands]  # (arc, half width) where a strand must be up
    for (a, sa, b, sb, sine), first_over in zip(found, over_first):
        strand, arc = (a, sa) if first_over else (b, sb)
        half = min((2.0 * RADIUS + 0.5 * RADIUS) / max(sine, 0.2), 8.0 * RADIUS)
        plateaus[strand].append((arc, half))
    heights = []
    for s, strand in enumerate(strands):
        zs = []
        for arc in strand.arc:
            h = 0.0
            for centre, half in plateaus[s]:
                d = strand.arc_distance(arc, centre)
                if d <= half:
                    h = 1.0
                elif d < half + RAMP:
                    h = max(h, 0.5 * (1.0 + math.cos(math.pi * (d - half) / RAMP)))
            zs.append(RADIUS + LIFT * h)
        heights.append(zs)
    return heights


def check(name, strands, heights, found, expected_crossings):
    if len(found) != expected_crossings:
        sys.exit(f"{name}: {len(found)} crossings in the projection, expected {expected_crossings}")
    points = [(s, i) for s, strand in enumerate(strands) for i in range(len(strand.p))]
    for x, (s, i) in enumerate(points):
        for (t, j) in points[x + 1:]:
            if s == t and strands[s].arc_distance(strands[s].arc[i], strands[s].arc[j]) < 2.0 * RADIUS + 1e-9:
                continue  # chain neighbours
            p, q = strands[s].p[i], strands[t].p[j]
            horizontal = math.dist(p, q)
            if horizontal >= 2.0 * RADIUS:
                continue
            dz = heights[s][i] - heights[t][j]
            if horizontal * horizontal + dz * dz < (2.0 * RADIUS) ** 2 * (1 - 1e-9):
                sys.exit(f"{name}: spheres {s}:{i} and {t}:{j} interpenetrate")
            # The tubes overlap in projection: that must be at a crossing of these two strands.
            near = any({a, b} == {s, t} and
                       strands[a].arc_distance(sa, strands[a].arc[i if a == s else j]) < 6.0 * RADIUS and
                       strands[b].arc_distance(sb, strands[b].arc[j if b == t else i]) < 6.0 * RADIUS
                       for a, sa, b, sb, _ in found)
            if not near:
                sys.exit(f"{name}: strands {s}:{i} and {t}:{j} overlap away from any crossing")


def even_in_space(points, closed):
    """The rope's sphere centres at an even spacing along the 3D curve: a rope is as long lifted over a
    crossing as lying flat, so every segment is SPACING long (the points are laid evenly in the plane first,
    which stretches the ramps)."""
    pts = list(points) + ([points[0]] if closed else [])
    s = [0.0]
    for a, b in zip(pts, pts[1:]):
        s.append(s[-1] + math.dist(a, b))
    segments = max(1, round(s[-1] / SPACING))
    step = s[-1] / segments
    out, seg = [], 0
    for k in range(segments if closed else segments + 1):
        target = min(step * k, s[-1])
        while seg + 2 < len(s) and s[seg + 1] < target:
            seg += 1
        t = 0.0 if s[seg + 1] == s[seg] else min(1.0, max(0.0, (target - s[seg]) / (s[seg + 1] - s[seg])))
        a, b = pts[seg], pts[seg + 1]
        out.append(tuple(a[i] + t * (b[i] - a[i]) for i in range(3)))
    return out


def write(name, title, strands, heights, colors):
    objects = []
    for k, (strand, zs) in enumerate(zip(strands, heights)):
        points = even_in_space([(p[0], p[1], z) for p, z in zip(strand.p, zs)], strand.closed)
        objects.append({
            "kind": "rope",
            "id": f"rope-{k + 1}",
            "name": title if len(strands) == 1 else f"{title} {k + 1}",
            "color": colors[k % len(colors)],
            "visible": True,
            "active": True,
            "radius": RADIUS,
            "closed": strand.closed,
            "points": [[round(c, 6) for c in p] for p in points],
        })
    scene = {"format": "overunder-scene", "version": 1, "objects": objects}
    text = json.dumps(scene, indent=2)
    # One point per line reads better than one number per line.
    text = text.replace("[\n          ", "[").replace(",\n          ", ", ").replace("\n        ]", "]")
    with open(os.path.join(HERE, name + ".ovu"), "w") as out:
        out.write(text + "\n")


def make(name, title, curves, expected, rule="height", colors=("#2980b9", "#c0392b")):
    strands = [Strand(points, closed, height) for points, closed, height in curves]
    found = crossings(strands)
    if callable(rule):
        over = [rule(strands, c) for c in found]
    elif rule == "height":
        over = [over_by_height(strands, c) for c in found]
    else:
        over = over_alternating(strands, found)
    heights = lay(strands, found, over)
    check(name, strands, heights, found, expected)
    write(name, title, strands, heights, colors)
    print(f"{name}.ovu: {len(strands)} rope(s), {sum(len(s.p) for s in strands)} spheres, {len(found)} crossings")


def closed_curve(f, scale, n=2000):
    pts = sample(lambda t: tuple(scale * c for c in f(t)), 0.0, 2.0 * math.pi, n)[:-1]
    return pts


def torus_2q(q):
    return lambda t: ((2.0 + math.cos(q * t)) * math.cos(2 * t), (2.0 + math.cos(q * t)) * math.sin(2 * t))


def crossing_point(strands, c):
    a, sa = c[0], c[1]
    return strands[a].p[int(sa / SPACING) % len(strands[a].p)]


def reef(strands, c):
    """Square (reef) knot: each rope's two parts pass on the same side of the other rope's bight. Rope B passes
    over both sides of A's bight on the right, and over both of A's legs where its own bight turns on the left;
    in the middle, where B's legs cross A's legs, B goes under. (The alternating assignment of this projection
    is the granny knot instead.)"""
    x, _ = crossing_point(strands, c)
    b_over = REEF_PATTERN["right" if x > 8.0 else "left" if x < -8.0 else "middle"]
    first_is_a = c[0] == 0
    return not b_over if first_is_a else b_over


REEF_PATTERN = {"right": True, "left": True, "middle": False}


def main():
    # Trefoil: the (2,3) torus knot.
    trefoil = lambda t: (math.sin(t) + 2 * math.sin(2 * t), math.cos(t) - 2 * math.cos(2 * t))
    trefoil_z = lambda u: -math.sin(3 * 2 * math.pi * u)
    make("trefoil", "Trefoil", [(closed_curve(trefoil, 3.0), True, trefoil_z)], 3)

    eight = lambda t: ((2 + math.cos(2 * t)) * math.cos(3 * t), (2 + math.cos(2 * t)) * math.sin(3 * t))
    eight_z = lambda u: math.sin(4 * 2 * math.pi * u)
    make("figure-eight", "Figure-eight", [(closed_curve(eight, 3.2), True, eight_z)], 4)

    cinq_z = lambda u: -math.sin(5 * 2 * math.pi * u)
    make("cinquefoil", "Cinquefoil", [(closed_curve(torus_2q(5), 4.5), True, cinq_z)], 5)

    # Hopf link: two circles, each over the other once.
    circle = lambda cx: [(cx + 6.0 * math.cos(2 * math.pi * k / 400), 6.0 * math.sin(2 * math.pi * k / 400))
                         for k in range(400)]
    make("hopf-link", "Hopf link", [(circle(-3.5), True, None), (circle(3.5), True, None)], 2, rule="alternating")

    # Overhand knot: the trefoil opened at the tip of a lobe, with two tails running out.
    scale, cut = 3.0, 0.45
    f = lambda t: (scale * (math.sin(t) + 2 * math.sin(2 * t)), scale * (math.cos(t) - 2 * math.cos(2 * t)))
    body = sample(f, math.pi + cut, 3 * math.pi - cut, 1800)
    def tail(end, before, away):
        # A Hermite curve leaving the body along its own direction and bending away from the other tail.
        (x, y), (px, py) = end, before
        tx, ty = x - px, y - py
        n = math.hypot(tx, ty)
        t0 = (9.0 * tx / n, 9.0 * ty / n)
        p1, t1 = (x + away * 7.0, y - 14.0), (away * 3.0, -10.0)
        out = []
        for k in range(1, 61):
            u = k / 60
            h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
            h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
            out.append((h00 * x + h10 * t0[0] + h01 * p1[0] + h11 * t1[0],
                        h00 * y + h10 * t0[1] + h01 * p1[1] + h11 * t1[1]))
        return out
    start_tail = tail(body[0], body[1], 1.0)[::-1]
    end_tail = tail(body[-1], body[-2], -1.0)
    points = start_tail + body + end_tail
    make("overhand", "Overhand knot", [(points, False, None)], 3, rule="alternating")

    # Square (reef) knot: two bights interlocked. Rope A comes in from the left along y = +-3 and turns on the
    # right; rope B comes in from the right along y = +-1.5 inside A's bight, widens to y = +-6 in the middle
    # and turns on the left around A's legs. Alternating crossings.
    def bight(leg_y, reach, turn_x, radius, side):
        pts = [(-side * reach + side * k * (reach + turn_x) / 60, leg_y) for k in range(61)]
        for k in range(1, 60):
            a = math.pi / 2 - math.pi * k / 60
            pts.append((turn_x * side + side * radius * math.cos(a), radius * math.sin(a)))
        pts += [(turn_x * side - side * k * (reach + turn_x) / 60, -leg_y) for k in range(61)]
        return pts
    a_rope = bight(3.0, 16.0, 6.0, 3.0, 1.0)
    def b_leg_y(x, sign):
        # y = +-1.5 for x > 2, +-6 for x < -2, a smooth blend between.
        if x >= 2.0:
            return 1.5 * sign
        if x <= -2.0:
            return 6.0 * sign
        w = 0.5 * (1 - math.cos(math.pi * (2.0 - x) / 4.0))
        return sign * (1.5 + 4.5 * w)
    b_rope = [(16.0 - k * 22.0 / 120, b_leg_y(16.0 - k * 22.0 / 120, 1)) for k in range(121)]
    for k in range(1, 60):
        a = math.pi / 2 + math.pi * k / 60
        b_rope.append((-6.0 + 6.0 * math.cos(a), 6.0 * math.sin(a)))
    b_rope += [(-6.0 + k * 22.0 / 120, b_leg_y(-6.0 + k * 22.0 / 120, -1)) for k in range(121)]
    grow = lambda pts: [(1.6 * x, 1.6 * y) for x, y in pts]
    make("square-knot", "Square knot", [(grow(a_rope), False, None), (grow(b_rope), False, None)], 6,
         rule=reef)


if __name__ == "__main__":
    main()
