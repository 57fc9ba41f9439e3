# V-GAS-001: manufactured solution of the gas solver with variable eps_g (space+time refinement).
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,560
set output casedir.'/'.caseid.'.png'
# rows of the series interleave: grep picks one series, so that its line is not broken
sel(s) = '< grep -E "^'.s.'," "'.casedir.'/V-GAS-001.csv"'
set key top left
set logscale xy
set format x '%g'
set xtics (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1)
set format y cb_log
set xlabel 'grid spacing h [m] (time step refined with h)'
set ylabel 'RMS error of the gas velocity u [m/s]'
set title cb_title('V-GAS-001: gas solver with variable {/Symbol e}_g against a manufactured solution')
plot sel('space\+time,heun') using 4:6 with linespoints lt 1 title 'Heun (SSP-RK2)', \
     sel('space\+time,euler') using 4:6 with linespoints lt 2 title 'forward Euler', \
     x**2 * 0.35 with lines lt 7 dt 2 title 'slope h^2', x * 0.066 with lines lt 8 dt 3 title 'slope h'
