#!/usr/bin/env bash
# Draws docs/images/performance.png: one horizontal bar per engine, ns per character on workload
# (2), and beside them the whole pose job of its 147-joint character (scalar, batch of 4, batch
# of 8: the expressions plus the pose conversion, in another colour), log scale (the bars span
# three orders of magnitude), fastest at the top. The bars run sideways so that every name is
# written out in full beside its bar.
#   utils/plot_performance.sh CHART.dat OUT.png            # utils/performance_report.py's chart data
#   utils/plot_performance.sh docs/performance.md OUT.png  # the figures of the page's tables
# CHART.dat holds one `"name" ns kind` line per bar, kind `expressions` or `job` (a line without a
# kind is an expression engine); from a page, the rows of the table under its "### (2)" heading
# are read (engine, ns per character), and from the table under "### The whole job" the rows
# "single thread" and "batch job, 4 / 8 characters per step" (their times in ns or µs), so the
# chart can be redrawn from the published figures without running the benchmarks.
set -euo pipefail
source="$1"
png="$2"
command -v gnuplot >/dev/null || { echo "plot_performance: needs gnuplot (utils/setup.sh installs gnuplot-nox)" >&2; exit 1; }
data="$(mktemp)"
trap 'rm -f "$data" "$data.raw"' EXIT
case "$source" in
  *.md)
    awk -F'|' 'function trim(s) { gsub(/^ +| +$/, "", s); return s }
               # "5.13 µs", "202 ns", "1.20 ms" -> ns
               function nanoseconds(s,   v) { s = trim(s); v = s; gsub(/[^0-9.]/, "", v)
                                              return s ~ /ms$/ ? v * 1e6 : s ~ /s$/ && s !~ /ns$/ ? v * 1e3 : v }
               /^### / { table = /^### \(2\)/ ? "engines" : /^### The whole job/ ? "job" : ""; next }
               !/^\|/ || $2 ~ /measurement|engine|---/ { next }
               table == "engines" { v = $3; gsub(/[ ,]/, "", v); printf "\"%s\" %s expressions\n", trim($2), v }
               table == "job" && trim($2) == "single thread" {
                 printf "\"whole pose job, scalar (double)\" %s job\n", nanoseconds($3) }
               table == "job" && trim($2) ~ /^batch job, [48] characters per step/ {
                 n = trim($2); sub(/^batch job, /, "", n); sub(/ characters.*/, "", n)
                 printf "\"whole pose job, batch of %s (float%s)\" %s job\n", n, n == 8 ? ", AVX2" : "", nanoseconds($3) }' \
        "$source" > "$data.raw"
    ;;
  *) cp "$source" "$data.raw" ;;
esac
# Every line with its kind (expression engines by default), fastest first.
awk -F'"' 'NF >= 3 { split($3, f, " "); printf "\"%s\" %s %s\n", $2, f[1], f[2] == "job" ? 1 : 0 }' "$data.raw" |
  sort -t'"' -k3 -g > "$data"
rm -f "$data.raw"
[ -s "$data" ] || { echo "plot_performance: no figures in $source" >&2; exit 1; }
rows="$(wc -l < "$data")"
gnuplot <<GP
set terminal pngcairo size 1000,$((150 + 34 * rows)) font "sans,11"
set output "$png"
set title "Rig (2), 134 expressions: ns per character (log scale, lower is better)\nblue: the expressions alone; orange: the whole pose job of its 147-joint character"
set logscale x
set xrange [10:*]
set grid xtics
set xlabel "ns per character (CPU)"
set yrange [$rows:-1]
set ytics scale 0
set lmargin 44
set rmargin 6
set style fill solid 0.8 border -1
unset key
plot "$data" using (\$2):0:(10):(\$2):(\$0-0.35):(\$0+0.35):(\$3 > 0 ? 0xee7733 : 0x4477aa):ytic(1) with boxxyerror linecolor rgb variable, \
     "" using (\$2):0:(sprintf(" %.0f", \$2)) with labels left notitle
GP
