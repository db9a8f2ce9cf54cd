#!/usr/bin/env bash
# Figs. 10-15: the 1D solid-fluid and solid-vacuum Riemann problems by the coupled solver
# at the paper's resolutions, the exact solution drawn in (fig10-15-riemann.py).
# Usage: paper_figures/fig10-15-riemann.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
build=${1:-$top/build}
out=${2:-$build/figures}
[ -x "$build/cesf" ] || { echo "fig10-15-riemann.sh: $build/cesf is missing; run 'make build' first" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "fig10-15-riemann.sh: gnuplot is missing; run 'make deps'" >&2; exit 2; }
/usr/bin/python3 "$here/fig10-15-riemann.py" "$build" "$out"
