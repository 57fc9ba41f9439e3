# V-COH-002: surrogate max relative error vs degree.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set logscale y
set format y cb_log
set xlabel 'degree of the surrogate'
set ylabel 'max relative force error on [D_{min}, D_r]'
set key top right
set title cb_title('V-COH-002: error of the capillary force surrogates against the exact law')
f = casedir.'/V-COH-002.csv'
plot f skip 1 using (strcol(1) eq 'sqrt-chebyshev' ? $2 : 1/0):3 w lp lt 1 title 'Chebyshev fit in sqrt(D) (cohbench default)', \
     f skip 1 using (strcol(1) eq 'polynomial5' ? $2 : 1/0):3 w p lt 2 ps 2 title 'paper polynomial (degree 5)'
