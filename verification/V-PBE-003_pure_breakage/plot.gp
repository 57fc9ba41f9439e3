# V-PBE-003: pure breakage to singlets: the solution n_i(t) beside its error.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 1100,480
set output casedir.'/'.caseid.'.png'
f = casedir.'/V-PBE-003.csv'
# rows of the sizes interleave: grep picks one size, so that its line is not broken
sel(i) = sprintf('< grep -E "^[^,#]*,%d," "%s"', i, f)
set multiplot layout 1,2 title cb_title('V-PBE-003: singlet-catalysed breakage, S = 5 sizes, against the logistic solution')
set xlabel 'dimensionless time {/Symbol a} M t'
set logscale y
set format y cb_log
set ylabel 'number density n_i [m^{-3}]'
set key bottom left
set title '(a) n_i: ODE (points), exact (lines)'
plot for [i=1:5] sel(i) using 1:4 with lines lt i title sprintf('size i = %d', i), \
     for [i=1:5] sel(i) using 1:3 with points lt i notitle
set ylabel 'relative error of n_i'
set key center left
set title '(b) relative error (tolerance 10^{-8} where n_i > 10^{-6} M)'
plot for [i=1:5] sel(i) using 1:($5+1e-20) with linespoints lt i title sprintf('size i = %d', i), \
     1e-8 with lines lt 7 dt 2 title 'tolerance'
unset multiplot
