"""Follow a rope's end back beside its own rope, as a loop knot is tied by following it through (the
figure-eight loop): the path runs beside the strand next to the end, 2.8 radii off its centreline (clear of touching it) on the end's
side, through the knot and out; each crossing the end makes there passes over or under as the strand it
follows passes the strand it crosses. Prints the path and the crossings to make under, for `overunder-cli lead`.

    python3 examples/follow_back.py SCENE ROPE_ID [--skip N] [--until X] [--cuts "X,Y X,Y ..."]
      SCENE    the scene with the end at the start of the strand to follow
      --skip N the spheres next to the end that are its own neighbourhood, not the strand to follow (200)
      --until  follow while the strand's x stays below X, then go on straight for 4 radii
      --cuts   cut the path into leads (steps) at the points of it nearest these, kept clear of crossings
Prints three lines per lead: its path "X,Y X,Y ...", "all" when the crossings it makes pass under (else
"-": over), and "step" when a step is recorded after it (else empty).
"""

import argparse
import json
import math


def intersect(p, q, a, b):
    """Where segments pq and ab cross in the plane, as (s along pq, t along ab), or None."""
    rx, ry = q[0] - p[0], q[1] - p[1]
    ux, uy = b[0] - a[0], b[1] - a[1]
    den = rx * uy - ry * ux
    if abs(den) < 1e-15:
        return None
    wx, wy = a[0] - p[0], a[1] - p[1]
    s = (wx * uy - wy * ux) / den
    t = (wx * ry - wy * rx) / den
    return (s, t) if 0 <= s < 1 and 0 <= t < 1 else None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("rope")
    parser.add_argument("--skip", type=int, default=200)
    parser.add_argument("--until", type=float, default=1e9)
    parser.add_argument("--cuts", default="")
    args = parser.parse_args()
    scene = json.load(open(args.scene))
    rope = next(o for o in scene["objects"] if o["id"] == args.rope)
    r = rope["radius"]
    pts = rope["points"]
    n = len(pts)
    end = pts[0]
    # The strand beside the end: the nearest sphere beyond the end's own neighbourhood, followed towards the
    # standing part (increasing index).
    j0 = min(range(args.skip, n), key=lambda i: math.dist(pts[i][:2], end[:2]))
    j1 = j0
    while j1 + 1 < n and pts[j1][0] < args.until:
        j1 += 1

    def normal(j):
        a, b = pts[max(j - 2, 0)], pts[min(j + 2, n - 1)]
        tx, ty = b[0] - a[0], b[1] - a[1]
        length = math.hypot(tx, ty) or 1.0
        return (-ty / length, tx / length)

    nx, ny = normal(j0)
    side = 1.0 if (end[0] - pts[j0][0]) * nx + (end[1] - pts[j0][1]) * ny > 0 else -1.0
    path, source = [], []
    for j in range(j0, j1 + 1, 2):
        nx, ny = normal(j)
        path.append((pts[j][0] + side * 2.8 * r * nx, pts[j][1] + side * 2.8 * r * ny))
        source.append(j)
    # An offset inside a bend tighter than the offset crosses itself in a small loop: cut each such loop at
    # its crossing, then smooth what is left, so that the end does not curl there.
    i = 0
    while i + 2 < len(path):
        for k in range(min(len(path) - 2, i + 40), i + 1, -1):
            hit = intersect(path[i], path[i + 1], path[k], path[k + 1])
            if hit:
                s = hit[0]
                point = (path[i][0] + s * (path[i + 1][0] - path[i][0]), path[i][1] + s * (path[i + 1][1] - path[i][1]))
                path[i + 1 : k + 1] = [point]
                source[i + 1 : k + 1] = [source[i + 1]]
                break
        i += 1
    for _ in range(4):
        path = [path[0]] + [
            (0.25 * a[0] + 0.5 * b[0] + 0.25 * c[0], 0.25 * a[1] + 0.5 * b[1] + 0.25 * c[1])
            for a, b, c in zip(path, path[1:], path[2:])
        ] + [path[-1]]
    last = pts[j1]
    path.append((last[0] + 8 * r, last[1] + side * 2.8 * r * normal(j1)[1]))
    source.append(j1)

    def over(j, k):
        """Whether the rope's strand at sphere j passes over its strand at sphere k where they cross."""
        best = None
        for a in range(max(j - 20, 0), min(j + 20, n - 1)):
            for b in range(max(k - 20, 0), min(k + 20, n - 1)):
                if abs(a - b) < 3:
                    continue
                hit = intersect(pts[a], pts[a + 1], pts[b], pts[b + 1])
                if hit:
                    s, t = hit
                    za = pts[a][2] + s * (pts[a + 1][2] - pts[a][2])
                    zb = pts[b][2] + t * (pts[b + 1][2] - pts[b][2])
                    d = abs(a - j) + abs(b - k)
                    if best is None or d < best[0]:
                        best = (d, za > zb)
        return True if best is None else best[1]

    # The crossings the end makes along the path, in order: with the rope as it lies (the end's own part
    # and the standing half) and with the path laid before; each at the path's segment it lies on.
    made = []
    for i in range(len(path) - 1):
        p, q = path[i], path[i + 1]
        hits = []
        for b in range(n - 1):
            if abs(b - source[i]) < 6:
                continue
            hit = intersect(p, q, pts[b], pts[b + 1])
            if hit:
                hits.append((hit[0], b))
        for k in range(i - 1):
            hit = intersect(p, q, path[k], path[k + 1])
            if hit:
                hits.append((hit[0], source[k]))
        for s, other in sorted(hits):
            made.append((i, not over(source[i], other)))
    # The leads: one per stretch of the path whose crossings all pass the same way (cut half way between two
    # that do not), so that each lead passes over all it meets or under all of it (`lead --under all`), and
    # steps recorded after the leads that end nearest the cuts asked for, kept clear of crossings.
    bounds = {0, len(path) - 1}
    for (a, first), (b, second) in zip(made, made[1:]):
        if first != second:
            bounds.add((a + b + 1) // 2)
    steps = set()
    for text in args.cuts.split():
        x, y = map(float, text.split(","))
        i = min(range(len(path)), key=lambda k: math.dist(path[k], (x, y)))
        while any(abs(i - at) * r < 3 * r for at, _ in made) and i + 1 < len(path):
            i += 1
        bounds.add(i)
        steps.add(i)
    bounds = sorted(bounds)
    for a, b in zip(bounds, bounds[1:]):
        states = {under for at, under in made if a <= at < b}
        print(" ".join(f"{x:.3f},{y:.3f}" for x, y in path[a + 1 : b + 1]))
        print("all" if states == {True} else "-")
        print("step" if b in steps or b == len(path) - 1 else "")


if __name__ == "__main__":
    main()
