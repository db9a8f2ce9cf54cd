#!/usr/bin/env bash
# Figs. 16-18: the contained explosion (§5.4.2, Table V) at low resolution on a uniform
# grid: pressure on the symmetry planes z = 0 and y = 0 at t = 1.30, 2.39 and 4.43, the
# copper's fraction contour 1/2 drawn over the cells; the detonation speed along the axis
# and the can's radial expansion into can-measures.json (fig16-18-can.py).
# The mesh: FIG16_CELLS (default 56,32,32, 0.6 per cell, about 3 minutes on one core;
# 112,64,64 is the paper's coarse mesh at 0.3, about 16 minutes on two ranks); FIG16_RANKS
# (default 1) ranks started by $MPIEXEC (default mpiexec; the results are the same on any
# number of ranks, bit for bit).
# Usage: paper_figures/fig16-18-can.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
build=${1:-$top/build}
out=${2:-$build/figures}
cells=${FIG16_CELLS:-56,32,32}
ranks=${FIG16_RANKS:-1}
launch=()
[ "$ranks" -gt 1 ] && launch=(${MPIEXEC:-mpiexec} -n "$ranks")
[ -x "$build/cesf" ] || { echo "fig16-18-can.sh: $build/cesf is missing; run 'make build' first" >&2; exit 2; }
mkdir -p "$out"
rm -rf "$out/can.tmp"
"${launch[@]}" "$build/cesf" run "$top/verification/contained-explosion/can-quarter.toml" --set "grid.cells=[$cells]" \
  --set grid.max_box_size=16 --out "$out/can.tmp" -q
rm -rf "$out/can" && mv "$out/can.tmp" "$out/can"
/usr/bin/python3 "$here/fig16-18-can.py" "$out/can" --json "$out/can-measures.json" --figures "$out/fig16-18" \
  --times 1.30,2.39,4.43
