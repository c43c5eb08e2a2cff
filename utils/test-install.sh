#!/usr/bin/env bash
# Installs a built rigc tree into a temporary prefix and uses it the way a game's build would:
# configure and build examples/engine against that prefix alone (find_package(rigc) ->
# rigc::runtime, rigc::rigc, rigc_add_rig()), run the engine on two rigs and the pose job on a
# character compiled during that build, and check what the package promises. Prints a report for FileCheck
# (test/install/install-and-build.test) and exits non-zero at the first failed check.
#
#   utils/test-install.sh BUILD_DIR SCRATCH_DIR [SOURCE_DIR]
#
# SCRATCH_DIR is deleted and recreated. Checks, in order:
#   - cmake --install puts bin/rigc and bin/rigc-inspect, the runtime library and headers, the
#     CMake package and the docs into the prefix; the installed rigc runs and names both
#     versions, and its `rigc inspect` runs the bin/rigc-inspect beside it;
#   - the exported rigc::runtime has no link dependency, and the example engine, linked with
#     rigc::runtime only, needs no shared library beyond the C++ and C runtimes;
#   - the example builds (both rigs compiled by rigc_add_rig, one also as C++, and a character by
#     rigc pose --write-character), runs (FastProgram on the rigs, Character on the character),
#     and the generated C++ agrees with the VM;
#   - a second build does nothing; touching one rig's source rebuilds that rig only (ninja -n and
#     the outputs' timestamps), and Ninja recorded the inputs from rigc's depfile;
#   - a .rigb whose format version the runtime does not know is refused naming both versions.
set -euo pipefail
build="$(cd "$1" && pwd)"
scratch="$2"
source_dir="$(cd "${3:-$(dirname "${BASH_SOURCE[0]}")/..}" && pwd)"
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$scratch"
mkdir -p "$scratch"
prefix="$scratch/prefix"

echo "== install"
cmake --install "$build" --prefix "$prefix" > "$scratch/install.log"
for f in bin/rigc bin/rigc-inspect lib/librigc_runtime.a include/rigc/Program.h include/rigc/Format.h \
         include/rigc/Operations.def lib/cmake/rigc/rigcConfig.cmake \
         lib/cmake/rigc/rigcConfigVersion.cmake lib/cmake/rigc/rigcTargets.cmake \
         lib/cmake/rigc/RigcRig.cmake share/doc/rigc/docs/tutorial.md share/doc/rigc/docs/README.md share/doc/rigc/README.md \
         share/doc/rigc/examples/scene/arm.ma; do
  [ -e "$prefix/$f" ] || fail "cmake --install did not write $f"
  echo "installed $f"
done
"$prefix/bin/rigc" --version
# The inspect options are rigc-inspect's alone (tools/CMakeLists.txt): their help proves the exec.
inspect_help="$("$prefix/bin/rigc" inspect --help)"
[[ "$inspect_help" == *--page-dir* ]] || fail "the installed rigc inspect --help does not show bin/rigc-inspect's options"
echo "rigc inspect runs bin/rigc-inspect"

echo "== the runtime's link interface"
# The exported target must carry no INTERFACE_LINK_LIBRARIES: nothing beyond the standard library.
if grep -A8 'add_library(rigc::runtime' "$prefix/lib/cmake/rigc/rigcTargets.cmake" \
   | grep -q INTERFACE_LINK_LIBRARIES; then
  fail "rigc::runtime exports link dependencies"
fi
echo "rigc::runtime link dependencies: none"

echo "== configure and build examples/engine against the prefix only"
# The rigs' sources are copied so that touching one below leaves the checkout alone.
cp -r "$source_dir/examples" "$scratch/examples"
cache="$build/CMakeCache.txt"
cxx="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")"
extra=()
# A sanitizer build's runtime archive needs the sanitizer runtimes at link time.
if grep -q '^RIGC_SANITIZE:BOOL=ON' "$cache"; then
  extra+=(-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
fi
engine="$scratch/engine"
cmake -S "$source_dir/examples/engine" -B "$engine" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_CXX_COMPILER="$cxx" -DRIGC_EXAMPLES_DIR="$scratch/examples" "${extra[@]}" \
  > "$scratch/configure.log" || { cat "$scratch/configure.log"; fail "configure"; }
grep -q "rigc_DIR:PATH=$prefix/lib/cmake/rigc" "$engine/CMakeCache.txt" \
  || fail "find_package(rigc) did not use the installed prefix"
echo "found rigc in the prefix"
ninja -C "$engine" > "$scratch/build1.log" || { cat "$scratch/build1.log"; fail "build"; }
grep -o 'rigc: compiling [a-z]* [a-z_]* -> [a-z_.]*' "$scratch/build1.log" | sort

echo "== libraries rig-engine and rig-character need"
# Only the C++ and C runtimes (and the loader): no tinyxml2, no compiler library.
for program in rig-engine rig-character; do
  ldd "$engine/$program" | awk '{print $1}' | sed 's/\.so.*//' | sort \
    | while read -r lib; do
        case "$lib" in
          linux-vdso|/lib*/ld-linux*|libstdc++|libm|libgcc_s|libc|libasan|libubsan) ;;
          *) fail "$program needs $lib" ;;
        esac
      done
done
echo "only the standard C++ and C runtimes"

echo "== run"
"$engine/rig-engine" "$engine/seed_rig.rigb" "$source_dir/examples/engine/seed-pose.txt"
"$engine/rig-engine" "$engine/arm_rig.rigb" "$source_dir/examples/engine/arm-pose.txt"
"$engine/rig-native" "$engine/arm_rig.rigb" "$source_dir/examples/engine/arm-pose.txt"
"$engine/rig-character" "$engine/female.rigc" "$source_dir/examples/engine/walk-frame.txt"

echo "== rebuild"
echo "second build: $(ninja -C "$engine" -n | tail -1)"
# CMake hands rigc's depfile to Ninja (rewritten under CMakeFiles/d/): it must name the rig's input.
if grep -l '^arm_rig.rigb:' "$engine"/CMakeFiles/d/*.d | xargs grep -q "$scratch/examples/scene/arm.ma"; then
  echo "ninja reads arm.ma from rigc's depfile for arm_rig.rigb"
else
  cat "$engine"/CMakeFiles/d/*.d >&2
  fail "no depfile naming arm.ma for arm_rig.rigb"
fi
touch -d '-2 seconds' "$scratch/marker"
# seed_rig.rigb's own time, to the nanosecond: it may have been written less than 2 s ago.
touch -r "$engine/seed_rig.rigb" "$scratch/seed-before"
touch "$scratch/examples/scene/arm.ma"
planned="$(ninja -C "$engine" -n)"
case "$planned" in *"rig arm_rig"*) ;; *) echo "$planned" >&2; fail "touching arm.ma plans no arm_rig rebuild" ;; esac
case "$planned" in *"rig seed_rig"*|*"character female"*)
  echo "$planned" >&2; fail "touching arm.ma rebuilds another rig" ;; esac
ninja -C "$engine" > "$scratch/build2.log"
grep -o 'rigc: compiling [a-z]* [a-z_]* -> [a-z_.]*' "$scratch/build2.log" | sort | sed 's/^/rebuilt: /'
[ "$engine/arm_rig.rigb" -nt "$scratch/marker" ] || fail "arm_rig.rigb was not rewritten"
[ "$engine/seed_rig.rigb" -nt "$scratch/seed-before" ] && fail "seed_rig.rigb was rewritten"
echo "seed_rig.rigb untouched"
# The character's inputs are listed by hand (rigc pose writes no depfile): one of its expression
# files must plan the character again, and nothing else.
touch "$scratch/examples/female-retarget/twist.expr"
planned="$(ninja -C "$engine" -n)"
case "$planned" in *"character female"*) ;; *) echo "$planned" >&2; fail "touching twist.expr plans no female.rigc rebuild" ;; esac
case "$planned" in *"compiling rig"*) echo "$planned" >&2; fail "touching twist.expr rebuilds a rig" ;; esac
echo "touching twist.expr plans female.rigc alone"

echo "== a newer format version"
python3 - "$engine/arm_rig.rigb" "$scratch/future.rigb" <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
version = struct.unpack_from("<H", data, 4)[0]   # u16 after the 4-byte magic
struct.pack_into("<H", data, 4, version + 1)
open(sys.argv[2], "wb").write(data)
PY
if "$engine/rig-engine" "$scratch/future.rigb" "$source_dir/examples/engine/arm-pose.txt" \
   > /dev/null 2> "$scratch/future.err"; then
  fail "the runtime accepted an unknown format version"
fi
cat "$scratch/future.err"
echo "== Debian package"
# cpack writes into the scratch directory, never into the build tree.
if command -v dpkg-deb > /dev/null; then
  cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/package" > "$scratch/cpack.log" \
    || { cat "$scratch/cpack.log"; fail "cpack -G DEB"; }
  deb="$(ls "$scratch"/package/rigc_*.deb)"
  dpkg-deb -c "$deb" | awk '{print $6}' \
    | grep -E '^\./usr/(bin/rigc|lib/librigc_runtime\.a|include/rigc/Program\.h|lib/cmake/rigc/rigcConfig\.cmake)$' \
    | sort
else
  echo "(dpkg-deb not installed: skipped)"
fi
echo "== done"
