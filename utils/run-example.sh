#!/usr/bin/env bash
# The README's first command: set up a fresh Debian machine, build rigc, and run it on the
# example rig shipped in examples/: the compiled IR of three expressions, the rig's outputs
# for a pose, and instruction counts at each optimization level.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/utils/setup.sh"
bash "$root/utils/build.sh"
rigc="${RIGC_BUILD_DIR:-$root/build}/tools/rigc"
cd "$root"
echo "== rigc compile examples/seed-rig.xml --emit=ir (the first three expressions, optimized)"
"$rigc" compile examples/seed-rig.xml --emit=ir | awk '/^expr /{n++} n<=3'
echo
echo "== rigc eval examples/seed-rig.xml --inputs examples/seed-pose.json"
"$rigc" eval examples/seed-rig.xml --inputs examples/seed-pose.json
