# Exact solutions of the paper's 1D Riemann problems: normal stress, velocity and
# density against x, from cesf-exact's point values (exact-points.csv).
# Usage: gnuplot -e "csv='DIR/exact-points.csv'; png='OUT.png'; ttl='…'" exact-riemann.gp
set datafile separator ","
set datafile missing "nan"
set terminal pngcairo size 900,1000 font ",10" noenhanced
stats csv using 1 nooutput
set xrange [STATS_min:STATS_max]
set output png
set multiplot layout 3,1 title ttl
set grid
set key off
set xlabel "x [mm]"
# Columns: 1 x, 2 material, 3 rho, 4 u, ..., 8 sigma_xx (see the CSV header).
set ylabel "sigma_xx [GPa]"
plot csv using 1:8 with lines lw 2 lc rgb "#b2182b"
set ylabel "u [km/s]"
plot csv using 1:4 with lines lw 2 lc rgb "#2166ac"
set ylabel "rho [g/cc]"
plot csv using 1:3 with lines lw 2 lc rgb "#1b7837"
unset multiplot
