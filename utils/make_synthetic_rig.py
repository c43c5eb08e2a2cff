#!/usr/bin/env python3
"""Writes a synthetic character rig with the seed talk's statistics, as XML export.

    make_synthetic_rig.py [--expressions 134] [--seed 1] [--helpers N] [--prefix P] > rig.xml

About 80% of the expressions are pure linear combinations of 1-4 inputs (what becomes one madd
chain), about 20% have one if/else on a comparison; inputs come from 68 animated joints x 9
channels, outputs go to helper joints (up to 176 of them, three channels each), and the constants
are written the way artists write them: `.I[0]/-30`, `(.I[0] - 102.79)/15`, `8.321 + ...`.
The same seed always gives the same rig.

Options for the character benchmarks (bench/jobs.cmake), none of which changes the default output:
--helpers N spreads the outputs over the first N helper joints only (a render skeleton with fewer
helpers, utils/make_synthetic_character.py); when there are more expressions than helper channels
(1340, 13400 for the compile-time growth benchmarks) further helpers `Extra<k>_AUTO` are added so
every output is still a distinct plug; --prefix P prefixes every joint name, so several characters'
rigs compile into one program without sharing a plug (the 45-character game). `generate()` is the
same thing for Python callers.
"""
import argparse
import random
import sys

CHANNELS = ["translateX", "translateY", "translateZ", "rotateX", "rotateY", "rotateZ",
            "scaleX", "scaleY", "scaleZ"]
SIDES = ["Left", "Right"]
PARTS = ["Shoulder", "Arm", "ForeArm", "Hand", "UpLeg", "Leg", "Foot", "Toe", "Thumb1", "Thumb2",
         "Index1", "Index2", "Middle1", "Middle2", "Ring1", "Ring2", "Pinky1", "Pinky2", "Breast",
         "Clavicle", "Scapula", "Hip", "Knee", "Ankle", "Wrist", "Elbow", "Heel", "Ball", "Calf",
         "Thigh", "Bicep", "Tricep"]
CENTRE = ["Hips", "Spine", "Spine1", "Spine2"]


def joints():
    names = list(CENTRE)
    for part in PARTS:
        for side in SIDES:
            names.append(side + part)
    return names[:68]


def term(rng, k):
    divisor = rng.choice([3, 5, 8, 10, 15, 20, 30, 35, 40, 45, 50, 60, 70, 80, 90, 180])
    sign = rng.choice(["", "-"])
    form = rng.random()
    if form < 0.6:
        return f"(.I[{k}]/{sign}{divisor})"
    if form < 0.85:
        return f".I[{k}]/{sign}{divisor}"
    return f"(.I[{k}] - {rng.uniform(-120, 120):.2f})/{divisor}"


def linear(rng, n, offset):
    parts = [term(rng, k) for k in range(n)]
    if rng.random() < 0.7:
        parts.insert(0, f"{rng.uniform(-15, 15):.3f}")
    return " + ".join(parts) if offset else " + ".join(parts)


def helper_joints(count=None):
    """The helper joints outputs go to, in the order --helpers truncates (default: all 176)."""
    helpers = [f"{side}{part}_AUTO" for part in PARTS for side in SIDES]
    helpers += [f"{side}{part}_DYN" for part in PARTS for side in SIDES]
    helpers += [f"{side}{part}Pad_AUTO" for part in PARTS for side in SIDES][:176 - len(helpers)]
    return helpers if count is None else helpers[:count]


def generate(expressions=134, seed=1, helpers=None, prefix=""):
    """The rig's XML text. helpers: how many helper joints take outputs (None: 176)."""
    rng = random.Random(seed)
    anim = [prefix + j for j in joints()]
    targets = [prefix + h for h in helper_joints(helpers)]
    outputs = [f"{h}.{c}" for h in targets for c in ("translateX", "translateY", "translateZ")]
    rng.shuffle(outputs)
    # More expressions than helper channels: extra helpers, appended after the shuffle so that
    # every rig that fitted before is unchanged.
    extra = 0
    while len(outputs) < expressions:
        outputs += [f"{prefix}Extra{extra}_AUTO.{c}" for c in ("translateX", "translateY",
                                                               "translateZ")]
        extra += 1
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             f"<!-- synthetic character: {expressions} expressions, seed {seed} "
             "(utils/make_synthetic_rig.py) -->",
             "<rig>"]
    for i in range(expressions):
        n = rng.choice([1, 1, 2, 2, 2, 3, 4])
        plugs = rng.sample([f"{j}.{c}" for j in anim for c in CHANNELS], n)
        out = outputs[i]
        if rng.random() < 0.2:
            op = rng.choice(["&lt;", "&gt;", "&gt;=", "&lt;="])
            threshold = rng.choice([0, 0, 10, 25, -15])
            ixp = (f"if (.I[0]{op}{threshold})&#13;&#10;{{.O[0] = {linear(rng, n, True)};}}"
                   f"&#13;&#10;else&#13;&#10;{{.O[0] = {linear(rng, n, True)};}}")
        else:
            ixp = f".O[0] = {linear(rng, n, True)};"
        init = f"{rng.uniform(-10, 10):.3f}"
        attrs = " ".join(f'i{k}="{p}"' for k, p in enumerate(plugs))
        lines.append(f'  <expression ixp="{ixp}" o0="{out}" init="{init}" {attrs}/>')
    lines.append("</rig>")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--expressions", type=int, default=134)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--helpers", type=int, default=None,
                    help="outputs go to the first N helper joints (default: all 176)")
    ap.add_argument("--prefix", default="", help="prefix for every joint name")
    args = ap.parse_args()
    sys.stdout.write(generate(args.expressions, args.seed, args.helpers, args.prefix))


if __name__ == "__main__":
    main()
