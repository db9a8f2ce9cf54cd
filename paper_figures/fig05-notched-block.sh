#!/usr/bin/env bash
# Fig. 5 of Miller & Colella (2002): the notched block before and after a rotation
# through 2π in 400 steps, drawn as the outline of every cell truncated by its
# reconstructed plane (the PLIC facets and the material side of the cell faces), not as
# an isosurface. Runs verification/interface-advection/notched-block-3d.toml with
# vof.facets = true (reused when the run folder is newer than the binary and the deck).
# Usage: paper_figures/fig05-notched-block.sh [BUILD_DIR] [OUT_DIR]
# FIG5_CELLS (default 100, the paper's 100³; 50 takes about 4× less time) sets the grid.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
build=${1:-$top/build}
out=${2:-$build/figures}
n=${FIG5_CELLS:-100}
cesf="$build/cesf"
deck="$top/verification/interface-advection/notched-block-3d.toml"
[ -x "$cesf" ] || { echo "fig05-notched-block.sh: $cesf is missing; run 'make build' first" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "fig05-notched-block.sh: gnuplot is missing; run 'make deps'" >&2; exit 2; }
mkdir -p "$out"
run="$out/fig05-run-$n"
if [ ! -f "$run/summary.json" ] || [ "$cesf" -nt "$run/summary.json" ] || [ "$deck" -nt "$run/summary.json" ]; then
  rm -rf "$run.tmp"
  "$cesf" run "$deck" --set "grid.cells=[$n,$n,$n]" --set vof.facets=true --set output.plot_interval=0 \
    --out "$run.tmp" -q
  rm -rf "$run" && mv "$run.tmp" "$run"
fi
first=$(ls "$run"/outline*.gp | head -1)
last=$(ls "$run"/outline*.gp | tail -1)
err=$(sed -n 's/.*"block.shape_error_L1": \([^,]*\),*/\1/p' "$run/summary.json" | xargs printf "%.3g")
gnuplot <<GP
set terminal pngcairo size 1400,700 font ",10" noenhanced
set output '$out/fig05-notched-block.png.tmp'
set multiplot layout 1,2 title "Fig. 5 (Miller & Colella 2002): notched block, ${n}^3 cells, before and after a rotation through 2 pi in 400 steps (L1 shape error $err)"
set view 62, 38, 1.35
set view equal xyz
set xrange [2:8]; set yrange [2:8]; set zrange [2:8]
unset key
set xyplane 0
set pm3d depthorder border lc rgb 'black' lw 0.3
set style fill solid 1.0
set xlabel 'x'; set ylabel 'y'; set zlabel 'z'
set title 'before (t = 0)'
splot '$first' using 1:2:3 with polygons fc rgb '#d9a066'
set title 'after one turn (t = 1, 400 steps)'
splot '$last' using 1:2:3 with polygons fc rgb '#d9a066'
unset multiplot
GP
mv "$out/fig05-notched-block.png.tmp" "$out/fig05-notched-block.png"
echo "$out/fig05-notched-block.png  (run: $run)"
