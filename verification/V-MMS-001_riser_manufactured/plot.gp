# V-MMS-001: manufactured solution of the full riser ODE system, error against the step size.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,560
set output casedir.'/'.caseid.'.png'
# rows of the series interleave: grep picks one series, so that its line is not broken
sel(s) = '< grep -E "^'.s.'," "'.casedir.'/V-MMS-001.csv"'
set key top left
set logscale xy
set format x cb_log
set format y cb_log
set xlabel 'time step h [s]'
set ylabel 'error against the manufactured solution'
set title cb_title('V-MMS-001: riser ODE system against a manufactured solution (fixed steps)')
plot sel('euler,[0-9]') using 3:4 with linespoints lt 1 title 'forward Euler (order 1)', \
     sel('rk4,[0-9]') using 3:4 with linespoints lt 2 title 'classical RK4 (order 4)'
