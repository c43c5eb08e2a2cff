#!/usr/bin/env python3
"""Writes a Maya ASCII scene's skeleton alone: its joints and their stored attributes, without
any other node or connection.

    joints_only_scene.py SCENE.ma > JOINTS.ma

bench/jobs.cmake builds examples/world/world.ma both whole and through this filter, so that
bench/JobBench.cpp can time the same skeleton's pose job with its world-space helpers
(constraints, matrix nodes) and without them. A `createNode joint` line and the indented
`setAttr` lines after it are kept, as are the comment lines and `currentUnit`; every other
`createNode` block and every `connectAttr` is dropped.
"""
import sys


def joints_only(lines):
    keep_block = True
    for line in lines:
        if line.startswith("createNode "):
            keep_block = line.split()[1] == "joint"
        elif not line[:1].isspace():
            # A top-level statement ends the block before it: kept only if it is a comment
            # or the scene's units.
            keep_block = False
            if line.startswith("//") or line.startswith("currentUnit") or not line.strip():
                yield line
            continue
        if keep_block:
            yield line


def main():
    with open(sys.argv[1]) as f:
        sys.stdout.writelines(joints_only(f.readlines()))


if __name__ == "__main__":
    main()
