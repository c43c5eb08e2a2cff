#!/usr/bin/env python3
"""Writes a synthetic character with the seed talk's statistics: a rig description + its expressions.

    make_synthetic_character.py --out-dir DIR [--name synthetic147] [--seed 1] [--expressions 134]
                                [--prefix P]

writes DIR/NAME.json (the rig description of docs/rig-format.md) and DIR/NAME.xml (the expressions
it names, from utils/make_synthetic_rig.py). The render skeleton has 147 joints: the 68 animated
joints make_synthetic_rig.py reads (Hips, a three-bone spine, and 32 parts per side, each parented
to the bone it belongs to: fingers on the hand, knee on the leg, ...), plus 79 helper joints, each
parented to the animated joint it is named after (LeftArm_AUTO under LeftArm). The expressions'
outputs all land on the helpers (make_synthetic_rig.py --helpers 79). Bind translations follow the
bone (Maya centimetres, mayaUnitsPerEngineUnit 100 as in the talk), and rotate orders, joint
orients and small bind rotations are varied so the pose job exercises every rotate order and
non-trivial orients. The same seed always gives the same character. This is what the whole-job
benchmark (bench/JobBench.cpp) and the allocation test run.
"""
import argparse
import json
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_synthetic_rig  # noqa: E402  (the expressions, reused rather than copied)

HELPERS = 79
ROTATE_ORDERS = ["xyz", "yzx", "zxy", "xzy", "yxz", "zyx"]

# Each part's parent part (same side), or a centre joint; and its bone offset from that parent
# (cm, for the left side: the right side mirrors X).
PART_PARENT = {
    "Shoulder": ("Spine2", (6, 18, 0)), "Arm": ("Shoulder", (14, 0, 0)),
    "ForeArm": ("Arm", (28, 0, 0)), "Hand": ("ForeArm", (25, 0, 0)),
    "UpLeg": ("Hips", (10, -6, 0)), "Leg": ("UpLeg", (0, -45, 0)),
    "Foot": ("Leg", (0, -42, 0)), "Toe": ("Foot", (0, -6, 14)),
    "Thumb1": ("Hand", (3, 0, 3)), "Thumb2": ("Thumb1", (3, 0, 1)),
    "Index1": ("Hand", (9, 0, 2)), "Index2": ("Index1", (4, 0, 0)),
    "Middle1": ("Hand", (9, 0, 0)), "Middle2": ("Middle1", (4, 0, 0)),
    "Ring1": ("Hand", (9, 0, -2)), "Ring2": ("Ring1", (4, 0, 0)),
    "Pinky1": ("Hand", (8, 0, -4)), "Pinky2": ("Pinky1", (3, 0, 0)),
    "Breast": ("Spine2", (9, 5, 10)), "Clavicle": ("Spine2", (4, 16, 4)),
    "Scapula": ("Clavicle", (6, -4, -8)), "Hip": ("Hips", (12, -4, 0)),
    "Knee": ("Leg", (0, -1, 5)), "Ankle": ("Foot", (0, -1, 0)),
    "Wrist": ("Hand", (-1, 0, 0)), "Elbow": ("ForeArm", (-1, 0, -4)),
    "Heel": ("Foot", (0, -7, -5)), "Ball": ("Foot", (0, -7, 10)),
    "Calf": ("Leg", (0, -15, -5)), "Thigh": ("UpLeg", (0, -20, 6)),
    "Bicep": ("Arm", (12, 2, 3)), "Tricep": ("Arm", (12, 0, -3)),
}
CENTRE_PARENT = {"Hips": (None, (0, 100, 0)), "Spine": ("Hips", (0, 10, 0)),
                 "Spine1": ("Spine", (0, 12, 0)), "Spine2": ("Spine1", (0, 12, 0))}


def rounded(values):
    return [round(v, 3) for v in values]


def skeleton(rng, prefix):
    """(joints, animated): joint dicts parent-first, and the animated joints' names."""
    anim = make_synthetic_rig.joints()
    assert len(anim) == 68
    records = {}
    for name in anim:
        if name in CENTRE_PARENT:
            parent, offset = CENTRE_PARENT[name]
        else:
            side = "Left" if name.startswith("Left") else "Right"
            part = name[len(side):]
            parent_part, offset = PART_PARENT[part]
            parent = parent_part if parent_part in CENTRE_PARENT else side + parent_part
            if side == "Right":
                offset = (-offset[0], offset[1], offset[2])
        records[name] = (parent, offset)

    def depth(name):
        d, p = 0, records[name][0]
        while p is not None:
            d, p = d + 1, records[p][0]
        return d

    # Parents before children: by depth, ties in the animation order.
    order = sorted(anim, key=lambda n: (depth(n), anim.index(n)))
    joints = []
    for name in order:
        parent, offset = records[name]
        joint = {"name": prefix + name, "parent": None if parent is None else prefix + parent,
                 "translate": list(offset),
                 "rotateOrder": rng.choice(ROTATE_ORDERS)}
        if rng.random() < 0.6:
            joint["jointOrient"] = rounded(rng.uniform(-30, 30) for _ in range(3))
        if rng.random() < 0.3:
            joint["rotate"] = rounded(rng.uniform(-10, 10) for _ in range(3))
        joints.append(joint)
    # Helpers hang off the joint they are named after (LeftArm_AUTO, LeftArm_DYN under LeftArm).
    for helper in make_synthetic_rig.helper_joints(HELPERS):
        owner = helper.split("_")[0]
        assert owner in records, helper
        joint = {"name": prefix + helper, "parent": prefix + owner,
                 "translate": rounded(rng.uniform(-4, 4) for _ in range(3)),
                 "rotateOrder": rng.choice(ROTATE_ORDERS)}
        if rng.random() < 0.5:
            joint["jointOrient"] = rounded(rng.uniform(-45, 45) for _ in range(3))
        if rng.random() < 0.5:
            joint["rotate"] = rounded(rng.uniform(-20, 20) for _ in range(3))
        if rng.random() < 0.2:
            joint["scale"] = rounded(rng.uniform(0.8, 1.2) for _ in range(3))
        joints.append(joint)
    return joints, [prefix + n for n in anim]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--name", default="synthetic147")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--expressions", type=int, default=134)
    ap.add_argument("--prefix", default="", help="prefix for every joint name")
    args = ap.parse_args()
    # The skeleton's randomness is separate from the expressions' so the expressions are exactly
    # make_synthetic_rig.py's for the same seed.
    rng = random.Random(f"skeleton-{args.seed}")
    joints, animated = skeleton(rng, args.prefix)
    assert len(joints) == 147, len(joints)
    xml = make_synthetic_rig.generate(args.expressions, args.seed, HELPERS, args.prefix)
    rig = {
        "name": f"{args.name}: synthetic character, seed {args.seed} "
                "(utils/make_synthetic_character.py)",
        "units": {"mayaUnitsPerEngineUnit": 100, "angle": "degrees"},
        "joints": joints,
        "animated": animated,
        "expressions": [args.name + ".xml"],
    }
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, args.name + ".xml"), "w") as f:
        f.write(xml)
    with open(os.path.join(args.out_dir, args.name + ".json"), "w") as f:
        # One joint per line, like examples/female-retarget/female.json.
        text = json.dumps({k: v for k, v in rig.items() if k != "joints"}, indent=1)
        body = ",\n".join("  " + json.dumps(j) for j in joints)
        f.write(text[:-2] + ',\n "joints": [\n' + body + "\n ]\n}\n")


if __name__ == "__main__":
    main()
