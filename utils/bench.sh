#!/usr/bin/env bash
# Runs the whole benchmark suite once and writes the figures of docs/performance.md:
#
#   bash utils/bench.sh [MIN_TIME_SECONDS]       default 0.5 s per benchmark, 3 repetitions
#
# Installs what the machine lacks (utils/setup.sh), builds a Release tree in build-bench/ (or
# $RIGC_BENCH_BUILD_DIR), runs rigc-bench (every engine, workload, job, compile benchmark) with
# JSON output, measures the compiled sizes with the rigc just built, and writes into
# build-bench/performance/: results.json, sizes.json, tables.md (the tables of
# docs/performance.md, every ratio from this one run) and performance.png (the chart, gnuplot).
# Run it on an otherwise idle machine: the ratios are within one run, but a busy second core
# hides the thread pool's scaling.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RIGC_BENCH_BUILD_DIR:-$root/build-bench}"
min_time="${1:-0.5}"
bash "$root/utils/setup.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRIGC_BUILD_TESTS=OFF >/dev/null
ninja -C "$build" rigc rigc-bench
out="$build/performance"
mkdir -p "$out"

# Sizes: the workloads rigc-bench runs, compiled at -O2 with plug names kept and stripped.
gen="$build/bench/generated"
python3 - "$build/tools/rigc" "$out/sizes.json" "$root/examples/seed-rig.xml:36" \
        "$gen/synthetic134.xml:134" "$gen/synthetic255.xml:255" <<'PY'
import json, os, subprocess, sys, tempfile
rigc, out, rigs = sys.argv[1], sys.argv[2], sys.argv[3:]
result = {"rigs": []}
with tempfile.TemporaryDirectory() as tmp:
    for spec in rigs:
        path, expressions = spec.rsplit(":", 1)
        sizes = {}
        for names in ("keep", "strip"):
            target = os.path.join(tmp, f"{names}.rigb")
            subprocess.run([rigc, "compile", path, "-O2", f"--plug-names={names}", "-o", target], check=True)
            sizes[names] = os.path.getsize(target)
        result["rigs"].append({"name": os.path.basename(path), "expressions": int(expressions), **sizes})
json.dump(result, open(out, "w"), indent=1)
PY

"$build/bench/rigc-bench" --benchmark_min_time="$min_time" --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true \
    --benchmark_out="$out/results.json" --benchmark_out_format=json
python3 "$root/utils/performance_report.py" "$out/results.json" "$out/sizes.json" \
    --markdown "$out/tables.md" --chart-data "$out/chart.dat"
bash "$root/utils/plot_performance.sh" "$out/chart.dat" "$out/performance.png"
echo "bench: tables in $out/tables.md, chart in $out/performance.png"
