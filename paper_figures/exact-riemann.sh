#!/usr/bin/env bash
# Regenerates the exact-solution figures of Tables II and III (stress, velocity and
# density at t = 10 µs) and their wave-structure reports.
# Usage: paper_figures/exact-riemann.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
build=${1:-$top/build}
out=${2:-$build/figures}
exact="$build/cesf-exact"
[ -x "$exact" ] || { echo "exact-riemann.sh: $exact is missing; run 'make build' first" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "exact-riemann.sh: gnuplot is missing; run 'make deps'" >&2; exit 2; }
mkdir -p "$out"
run() {  # name deck title
  "$exact" "$top/$2" --points 2001 --out "$out/$1" >/dev/null
  gnuplot -e "csv='$out/$1/exact-points.csv'; png='$out/$1.png.tmp'; ttl='$3'" "$here/exact-riemann.gp"
  mv "$out/$1.png.tmp" "$out/$1.png"
  echo "$out/$1.png  (waves: $out/$1/waves.txt)"
}
run table2-exact verification/solid-fluid/table2.toml \
  "Table II, exact (instantaneous-reaction limit): copper at 2 km/s on the reacting gas, t = 10 us"
run table2-inert-exact verification/solid-fluid/table2-inert.toml \
  "Table II, inert variant (Qdot0 = 0), exact: copper at 2 km/s on the gas, t = 10 us"
run table3-exact verification/solid-vacuum/table3.toml \
  "Table III, exact: compressed copper released into vacuum, t = 10 us"
