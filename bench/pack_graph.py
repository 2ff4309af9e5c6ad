#!/usr/bin/env python3
"""Packs a large graph file for docs/results/: compact JSON, the arcs' motion poses rounded (to
significant digits or to decimal places), xz-compressed. States' poses stay exact. Rounding can move a pose that grazed a
contact into penetration or another CF, so the rounded graph is verified with catlas, and every arc
verify names is stored exact; repeated until verify passes.

  bench/pack_graph.py SCENE FULL.json OUT.json.xz [--digits D | --decimals D] [--catlas BIN] [--rounds R]

--digits D rounds to D significant digits; --decimals D to D decimal places, whole numbers written
as integers (shorter for a pose's many entries near 0 and its last row, 0 0 0 1).

Prints the arcs kept exact and the packed size. Exit 1 when verify still fails after R rounds, or
fails on a state (states are never rounded, so that is the full graph's own failure)."""
import argparse
import json
import lzma
import os
import re
import subprocess
import sys
import tempfile


def significant(digits):
    return lambda x: float(f"{x:.{digits}g}")


def decimal_places(places):
    def r(x):
        y = round(x, places) + 0.0  # + 0.0: no -0.0
        return int(y) if y == int(y) else y
    return r


def pack(graph, rounded, exact):
    out = dict(graph)
    arcs = []
    for a in graph["arcs"]:
        if (a["from"], a["to"]) in exact:
            arcs.append(a)
            continue
        b = dict(a)
        b["poses"] = [[rounded(x) for x in p] for p in a["poses"]]
        arcs.append(b)
    out["arcs"] = arcs
    return json.dumps(out, separators=(",", ":"))


def failures(catlas, scene, text):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        f.write(text)
        path = f.name
    try:
        r = subprocess.run([catlas, "verify", scene, path], capture_output=True, text=True)
    finally:
        os.unlink(path)
    lines = (r.stdout + r.stderr).splitlines()
    arcs = set()
    states = []
    for line in lines:
        m = re.search(r"arc (\d+)-(\d+) pose \d+:", line)
        if m:
            arcs.add((int(m.group(1)), int(m.group(2))))
        elif line.startswith("FAIL state "):
            states.append(line.strip())
    return r.returncode, arcs, states, lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("full")
    ap.add_argument("out")
    rounding = ap.add_mutually_exclusive_group()
    rounding.add_argument("--digits", type=int, default=7)
    rounding.add_argument("--decimals", type=int)
    ap.add_argument("--catlas", default="build/app/catlas")
    ap.add_argument("--rounds", type=int, default=4)
    args = ap.parse_args()
    graph = json.load(open(args.full))
    if args.decimals is not None:
        rounded, how = decimal_places(args.decimals), f"{args.decimals} decimal places"
    else:
        rounded, how = significant(args.digits), f"{args.digits} significant digits"
    exact = set()
    for round_ in range(args.rounds):
        text = pack(graph, rounded, exact)
        code, arcs, states, lines = failures(args.catlas, args.scene, text)
        if states:
            print("verify fails on states (not rounded):", *states, sep="\n  ")
            return 1
        if code == 0:
            data = lzma.compress(text.encode(), preset=9 | lzma.PRESET_EXTREME)
            open(args.out, "wb").write(data)
            print(f"{args.out}: {len(data)} bytes, {len(graph['arcs'])} arcs, {how}, "
                  f"exact: {sorted(exact) or 'none'}")
            return 0
        if not arcs:
            print("verify failed without naming an arc:", *lines[-5:], sep="\n  ")
            return 1
        print(f"round {round_ + 1}: arcs failing rounded, kept exact: {sorted(arcs - exact)}")
        exact |= arcs
    print(f"verify still fails after {args.rounds} rounds")
    return 1


if __name__ == "__main__":
    sys.exit(main())
