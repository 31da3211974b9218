# Statistical error of the paper's headline numbers against wall time, from
# gg_bench_accuracy's output (Fig. 1 system, one core).
# Usage: gnuplot -e "acc='FILE'" accuracy.gp   (writes accuracy.svg)
set terminal svg size 640,440 dynamic font "sans,12" noenhanced
set output "accuracy.svg"
set logscale xy; set grid lc rgb "#dddddd"; set key top right
set format y "%.0e"
set xlabel "wall time (s, one core)"; set ylabel "error (one standard error)"
set title "Fig. 1 system: error against run time (16 blocks; jackknife for a2)"
plot acc u 2:6 every ::1 w lp pt 7 t "gamma, relative", \
     acc u 2:4 every ::1 w lp pt 5 t "E, relative", \
     acc u 2:8 every ::1 w lp pt 4 dt 2 t "T_g, relative", \
     acc u 2:10 every ::1 w lp pt 9 t "a2, absolute", \
     acc u 2:12 every ::1 w lp pt 11 t "alpha, absolute", \
     [0.3:20] 1.2e-2 * (x / 0.3)**-0.5 w l lc rgb "#888888" dt 3 t "wall^-1/2"
