#!/usr/bin/env bash
# Draws docs/images/performance.png from utils/performance_report.py's chart data: one bar per
# engine, ns per character on workload (2), log scale (the engines span two orders of magnitude).
#   utils/plot_performance.sh CHART.dat OUT.png
set -euo pipefail
data="$1"
png="$2"
command -v gnuplot >/dev/null || { echo "plot_performance: needs gnuplot (utils/setup.sh installs gnuplot-nox)" >&2; exit 1; }
gnuplot <<GP
set terminal pngcairo size 1000,520 font "sans,10"
set output "$png"
set title "One character, 134 expressions: ns per character (log scale, lower is better)"
set style data histograms
set style fill solid 0.8 border -1
set boxwidth 0.7
set logscale y
set yrange [10:*]
set grid ytics
set ylabel "ns per character (CPU)"
set xtics rotate by -30 left
set bmargin 9
unset key
plot "$data" using 2:xtic(1) linecolor rgb "#4477aa", \
     "" using 0:(\$2*1.25):(sprintf("%.0f", \$2)) with labels notitle
GP
