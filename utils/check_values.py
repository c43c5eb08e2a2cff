#!/usr/bin/env python3
"""Compares a JSON object of plug -> value (read from stdin) with an expected one.

    rigc eval rig.xml --inputs pose.json | check_values.py expected.json [--tol 1e-5]

Passes when both have the same plugs and every value is within tol * max(1, |expected|).
Used by lit tests whose expected values were computed independently of rigc (by hand or
with double-precision Python), since rigc evaluates in float32.
"""
import argparse
import json
import math
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("expected")
    ap.add_argument("--tol", type=float, default=1e-5)
    args = ap.parse_args()
    got = json.load(sys.stdin)
    with open(args.expected) as f:
        want = json.load(f)
    bad = []
    for k in sorted(set(got) | set(want)):
        if k not in got:
            bad.append(f"missing output {k}")
        elif k not in want:
            bad.append(f"unexpected output {k} = {got[k]}")
        else:
            g, w = got[k], want[k]
            if g is None or not math.isclose(g, w, rel_tol=0, abs_tol=args.tol * max(1.0, abs(w))):
                bad.append(f"{k}: got {g}, expected {w}")
    for line in bad:
        print(line)
    print(f"{len(want) - len(bad)} passed, {len(bad)} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
