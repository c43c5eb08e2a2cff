#!/usr/bin/env python3
"""Lays out `rigc compile RIG --emit=dot --dot=deps` to read at a page's width.

    rigc compile rig.xml --emit=dot --dot=deps | utils/deps_layout.py \\
      | ccomps -x | dot | gvpack -array_1 | neato -s -n2 -Tpng -o deps.png

Graphviz ranks the whole dependency graph top to bottom by its longest chain, so the 36
expressions of examples/seed-rig.xml become one row 14781 pixels wide. This filter changes the
layout and leaves what is drawn alone (every plug, expression and edge, with its .i[n] / .o[n]
slot), so that the pipeline above draws each connected group of expressions (the ones sharing an
input plug, or a chain where one reads another's output) left to right, plugs read on the left,
expressions in the middle, plugs written on the right, and stacks the groups in one column:

- the `dependencies` cluster around the graph is dropped (ccomps splits the graph into its
  connected components, which a cluster would hold together), and the graph runs left to right;
- a plug's node is a rounded box, its name broken before the attribute (`LeftFootMK_AUTO` over
  `.translateY`), which halves the width of the plug columns;
- the `.o[n]` slot of an expression's edge to the plug it writes becomes a head label (a plug has
  one writer, so these never collide), which saves a column of edge labels.

It relies on the names rigc's DotEmitter gives the dependency graph's nodes: `pN` for plugs,
`xN` for expressions.
"""
import re
import sys

PLUG_LABEL = re.compile(r'^(\s*p\d+ \[)shape=ellipse, label="([^".]+)\.([^"]*)"\];$')
WRITE_EDGE = re.compile(r"^(\s*x\d+ -> p\d+ \[)label=")
DEFAULTS = [
    "  rankdir=LR;",
    "  ranksep=0.3;",
    "  nodesep=0.08;",
    '  node [margin="0.06,0.04"];',
    "  edge [labelfontsize=10, labeldistance=2.4, labelangle=-40];",
]


def main():
    lines = sys.stdin.read().splitlines()
    if not any(re.match(r"\s*x\d+ \[", line) for line in lines):
        sys.exit("deps_layout.py: no expression nodes (xN) in the input: is it --dot=deps?")
    out, depth, cluster_depth = [], 0, None
    for line in lines:
        stripped = line.strip()
        if stripped.startswith("subgraph cluster_dependencies"):
            cluster_depth = depth
            depth += 1
            continue
        if cluster_depth is not None and depth == cluster_depth + 1 and \
                stripped == 'label="dependencies";':
            continue
        if stripped == "}":
            depth -= 1
            if depth == cluster_depth:
                cluster_depth = None
                continue
        elif stripped.endswith("{"):
            depth += 1
        plug = PLUG_LABEL.match(line)
        if plug:
            line = f'{plug.group(1)}shape=box, style=rounded, label="{plug.group(2)}\\n.{plug.group(3)}"];'
        line = WRITE_EDGE.sub(r"\1headlabel=", line)
        out.append(line)
    print("\n".join(out[:1] + DEFAULTS + out[1:]))


if __name__ == "__main__":
    main()
