#!/usr/bin/env bash
# Draws docs/images/performance.png: one horizontal bar per engine, ns per character on workload
# (2), log scale (the engines span two orders of magnitude), fastest at the top. The bars run
# sideways so that every engine's name is written out in full beside its bar.
#   utils/plot_performance.sh CHART.dat OUT.png            # utils/performance_report.py's chart data
#   utils/plot_performance.sh docs/performance.md OUT.png  # the figures of the page's table (2)
# CHART.dat holds one `"engine" ns` line per engine; from a page, the rows of the table under
# its "### (2)" heading are read (engine, ns per character), so the chart can be redrawn from
# the published figures without running the benchmarks.
set -euo pipefail
source="$1"
png="$2"
command -v gnuplot >/dev/null || { echo "plot_performance: needs gnuplot (utils/setup.sh installs gnuplot-nox)" >&2; exit 1; }
data="$(mktemp)"
trap 'rm -f "$data"' EXIT
case "$source" in
  *.md)
    # | engine | ns per character | ... rows of the table after "### (2)", up to its end.
    awk -F'|' '/^### \(2\)/ { on = 1; next }
               on && /^\|/ && $2 !~ /engine|---/ { gsub(/^ +| +$/, "", $2); gsub(/[ ,]/, "", $3);
                                                   printf "\"%s\" %s\n", $2, $3; seen = 1; next }
               on && seen && !/^\|/ { exit }' "$source" | sort -t'"' -k3 -g > "$data"
    ;;
  *) sort -t'"' -k3 -g "$source" > "$data" ;;
esac
[ -s "$data" ] || { echo "plot_performance: no figures in $source" >&2; exit 1; }
rows="$(wc -l < "$data")"
gnuplot <<GP
set terminal pngcairo size 1000,$((120 + 34 * rows)) font "sans,11"
set output "$png"
set title "One character, 134 expressions: ns per character (log scale, lower is better)"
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
plot "$data" using (\$2):0:(10):(\$2):(\$0-0.35):(\$0+0.35):ytic(1) with boxxyerror linecolor rgb "#4477aa", \
     "" using (\$2):0:(sprintf(" %.0f", \$2)) with labels left notitle
GP
