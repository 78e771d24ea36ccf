#!/usr/bin/env python3
"""Swap every crossing of every knot up to N crossings (8 by default) and tabulate which swaps untie it.

    PYTHONPATH=build/python python3 examples/python/unknotting.py [--up-to N] [--out FOLDER]

Each knot of the Rolfsen table is laid out as a rope (overunder.new); each crossing of that rope is then
clicked (Scene.swap on a copy) and what the rope has become is identified. A knot of unknotting number one
shows at least one crossing that unties it. The knots are worked on two threads: the operations release
the GIL.
"""

import argparse
import concurrent.futures
import pathlib

import overunder


def swaps_of(name):
    scene = overunder.new(knot=name)
    crossings = [tuple(r["sample"]) for r in scene.layers()["regions"] if len(r["layers"]) >= 2]
    results = []
    for x, y in crossings:
        swapped = scene.copy()
        try:
            swapped.swap(x, y)
            results.append(swapped.identify()["knot"] or "?")
        except overunder.OperationError:
            results.append("refused")
    return name, results


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--up-to", type=int, default=8, help="largest crossing number (default 8)")
    parser.add_argument("--out", type=pathlib.Path, help="also write the table here as unknotting.tsv")
    args = parser.parse_args()
    names = [k["name"] for k in overunder.table() if 3 <= k["crossings"] <= args.up_to]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(swaps_of, names))
    lines = ["knot\tcrossings clicked\tuntied by\tbecomes"]
    for name, results in rows:
        untied = sum(r == "0_1" for r in results)
        lines.append(f"{name}\t{len(results)}\t{untied}\t{' '.join(results)}")
    print("\n".join(lines))
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "unknotting.tsv").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
