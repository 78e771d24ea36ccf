#!/usr/bin/env python3
"""Build the torus knots T(2, n) for odd n up to N (9 by default) and export their diagrams as SVG.

    PYTHONPATH=build/python python3 examples/python/torus_knots.py [--up-to N] [--out FOLDER]

T(2, n) is the closure of the two-strand braid sigma_1^n: overunder.new(braid=[1] * n). Each is identified
(T(2,3) is the trefoil 3_1, T(2,5) the cinquefoil 5_1, ...) and drawn with its crossings numbered.
"""

import argparse
import pathlib

import overunder


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--up-to", type=int, default=9, help="largest n (default 9)")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("torus-knots"),
                        help="folder for the SVG files (default torus-knots)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for n in range(3, args.up_to + 1, 2):
        scene = overunder.new(braid=[1] * n)
        found = scene.identify(convention="knotinfo")
        path = args.out / f"T2_{n}.svg"
        scene.export(path, numbers=True, layout="tidy", convention="knotinfo")
        print(f"T(2,{n}): {found['knot']}, {found['crossings']} crossings, {path}")


if __name__ == "__main__":
    main()
