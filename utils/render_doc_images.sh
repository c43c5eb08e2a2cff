#!/usr/bin/env bash
# Renders the pictures in docs/images/ with Graphviz (Debian package graphviz):
#   seed-c-O0.png / seed-c-O2.png  the seed's "Branching" expression before and after -O2
#   seed-rig-deps.png              which plugs drive which expression in examples/seed-rig.xml,
#                                  laid out by utils/deps_layout.py to read at a page's width:
#                                  one group of connected expressions a row, left to right
# Usage: utils/render_doc_images.sh [path/to/rigc]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rigc="${1:-$root/build/tools/rigc}"
command -v dot >/dev/null || { echo "render_doc_images: needs Graphviz's dot (apt-get install graphviz)" >&2; exit 1; }
out="$root/docs/images"
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/branching.xml" <<'XML'
<rig><expression id="RightElbow_AUTO_translateY"
  ixp="if(.I[0]&gt;=25){.O[0]=((.I[0]-25)/4)+(.I[1]/-60);}else{.O[0]=(.I[1]/-60);}"
  o0="RightElbow_AUTO.translateY" i0="RightForeArm.rotateZ" i1="RightForeArm.rotateY"/></rig>
XML
"$rigc" compile "$tmp/branching.xml" --emit=dot --dot=trees -O0 | dot -Tpng -o "$out/seed-c-O0.png"
"$rigc" compile "$tmp/branching.xml" --emit=dot --dot=trees -O2 | dot -Tpng -o "$out/seed-c-O2.png"
# ccomps exits 1 when the graph has more than one component, which is the point here.
components() { ccomps -x "$@" || [ $? -eq 1 ]; }
"$rigc" compile "$root/examples/seed-rig.xml" --emit=dot --dot=deps \
  | python3 "$root/utils/deps_layout.py" | components | dot | gvpack -array_1 -m 6 \
  | neato -s -n2 -Tpng -o "$out/seed-rig-deps.png"
echo "wrote $out/seed-c-O0.png $out/seed-c-O2.png $out/seed-rig-deps.png"
