#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_commands (fuzz/corpus/fuzz_commands/) from the project's
examples and test inputs. Each seed is one option byte (fuzz/fuzz_commands.cpp: bits 0..2 the
kind, bit 3 also strip names, bits 4..5 the -O level or the rig description's file kind) and the
file, or for a rig description its JSON, a NUL, and its expression files NUL-separated. The
.rigb and .rigc seeds are compiled with the rigc given, so run this again after a format change
(the regression-* seeds, inputs fuzzing found, are kept):

    python3 fuzz/make_commands_corpus.py build/tools/rigc
"""
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
out_dir = os.path.join(root, "fuzz", "corpus", "fuzz_commands")
rigc = sys.argv[1]

XML, EXPR, MA, RIG, RIGB, RIGC = 0, 1, 2, 3, 4, 5
STRIP = 8


def level(n):
    return n << 4


def read(rel):
    with open(os.path.join(root, rel), "rb") as f:
        return f.read()


def seed(name, option, data):
    with open(os.path.join(out_dir, name), "wb") as f:
        f.write(bytes([option]) + data)


def rig_description(rel, ext_bits, ext):
    """The description with its expression files renamed e1.<ext>, e2.<ext>, ..."""
    doc = json.loads(read(rel))
    files = doc["expressions"] if isinstance(doc["expressions"], list) else [doc["expressions"]]
    doc["expressions"] = ["e%d%s" % (k + 1, ext) for k in range(len(files))]
    parts = [json.dumps(doc, indent=1).encode()]
    for f in files:
        parts.append(read(os.path.join(os.path.dirname(rel), f)))
    return level(ext_bits), b"\0".join(parts)


os.makedirs(out_dir, exist_ok=True)
for old in os.listdir(out_dir):
    if not old.startswith("regression-"):
        os.remove(os.path.join(out_dir, old))

seed("xml-seed-rig-O2", XML | level(2), read("examples/seed-rig.xml"))
seed("xml-lower-o0-O0-strip", XML | STRIP, read("test/frontend/lower-o0.xml"))
seed("expr-shoulder-O1", EXPR | level(1), read("examples/RightShoulderTop_AUTO.expr"))
seed("expr-pad-O2-strip", EXPR | level(2) | STRIP, read("test/pose/Inputs/pad.expr"))
seed("ma-arm-O2", MA | level(2), read("examples/scene/arm.ma"))
# Constraints, matrix and utility nodes in world space (their stages).
seed("ma-world-O2", MA | level(2), read("examples/world/world.ma"))
for name, rel in [("rig-ok", "test/pose/Inputs/ok.json"),
                  ("rig-female", "examples/female-retarget/female.json")]:
    bits, data = rig_description(rel, 0, ".expr")
    seed(name, RIG | bits, data)

with tempfile.TemporaryDirectory() as tmp:
    rigb = os.path.join(tmp, "seed.rigb")
    subprocess.run([rigc, "compile", os.path.join(root, "examples/seed-rig.xml"), "-o", rigb],
                   check=True)
    seed("rigb-seed-rig", RIGB, open(rigb, "rb").read())
    pad = os.path.join(tmp, "pad.rigb")
    subprocess.run([rigc, "compile", os.path.join(root, "test/pose/Inputs/pad.expr"), "-o", pad],
                   check=True)
    seed("rigb-pad", RIGB, open(pad, "rb").read())
    # The ok.json skeleton with its expressions compiled: a description naming a .rigb.
    doc = json.loads(read("test/pose/Inputs/ok.json"))
    doc["expressions"] = "e1.rigb"
    seed("rig-ok-rigb", RIG | level(3), json.dumps(doc).encode() + b"\0" + open(pad, "rb").read())
    for name, rel in [("rigc-female", "examples/female-retarget/female.json"),
                      ("rigc-ok", "test/pose/Inputs/ok.json")]:
        rigc_file = os.path.join(tmp, name + ".rigc")
        subprocess.run([rigc, "pose", os.path.join(root, rel), "--write-character", rigc_file],
                       check=True)
        seed(name, RIGC, open(rigc_file, "rb").read())
    # A character whose rig reads joints' world matrices (stages between joint transforms).
    world = os.path.join(tmp, "world.rigc")
    subprocess.run([rigc, "character", os.path.join(root, "examples/world/world.ma"), "-o", world],
                   check=True)
    seed("rigc-world", RIGC, open(world, "rb").read())
print("wrote %d seeds to %s" % (len(os.listdir(out_dir)), out_dir))
