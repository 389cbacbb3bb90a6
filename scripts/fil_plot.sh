#!/usr/bin/env bash
# Draws a firmware-in-the-loop run (the output of furuta_fil.elf under QEMU, or of the host
# build furuta_fil_host): arm and pendulum angles, velocities, torque and the controller's
# mode against time, with gnuplot.
# Usage: scripts/fil_plot.sh FIL_OUTPUT.txt FIGURE.png|FIGURE.svg [TITLE]
# Columns of a sample line: k mode faults | t theta1 dtheta1 theta2 dtheta2 torque | hex...
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 FIL_OUTPUT FIGURE.png|.svg [TITLE]" >&2; exit 2; }
in=$1 out=$2 title=${3:-"Cortex-M4F controller under QEMU (mps2-an386) against the float plant"}
[[ -s $in ]] || { echo "fil_plot.sh: $in: no such file or empty" >&2; exit 2; }
grep -q '^[0-9]' "$in" || { echo "fil_plot.sh: $in: no sample lines" >&2; exit 2; }
command -v gnuplot > /dev/null || { echo "fil_plot.sh: gnuplot not found" >&2; exit 2; }
case $out in
  *.png) term="pngcairo size 900,620 noenhanced" ;;
  *.svg) term="svg size 900,620 noenhanced" ;;
  *) echo "fil_plot.sh: $out: expected .png or .svg" >&2; exit 2 ;;
esac
tmp=$(mktemp "${out}.XXXXXX")
trap 'rm -f "$tmp"' EXIT
gnuplot <<GP
set terminal $term
set output "$tmp"
set datafile commentschars "#"
set multiplot layout 2,2 title "$title"
set grid
set xlabel "t [s]"
set ylabel "rad"
set title "Angles (theta2 = 0 upright, pi hanging)"
set key right center
plot "$in" using 5:6 with lines lw 1.5 title "theta1", "$in" using 5:8 with lines lw 1.5 title "theta2"
set key top right
set title "Angular velocities"
set ylabel "rad/s"
plot "$in" using 5:7 with lines lw 1.5 title "theta1_dot", "$in" using 5:9 with lines lw 1.5 title "theta2_dot"
set title "Torque command"
set ylabel "N m"
plot "$in" using 5:10 with lines lw 1.5 title "torque"
set title "Mode (1 swing-up, 2 catch, 3 balance)"
set ylabel ""
set yrange [0:4]
plot "$in" using 5:2 with steps lw 1.5 title "mode"
unset multiplot
GP
mv "$tmp" "$out"
trap - EXIT
echo "wrote $out"
