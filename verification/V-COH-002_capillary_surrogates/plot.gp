# V-COH-002: surrogate max relative error vs degree
set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale y
set xlabel 'degree'
set ylabel 'max relative error on [D_min, D_r]'
set key top right
set title 'V-COH-002: capillary force surrogates'
f = casedir.'/V-COH-002.csv'
plot f skip 1 using (strcol(1) eq 'sqrt-chebyshev' ? $2 : 1/0):3 w lp pt 7 title 'sqrt-chebyshev', \
     f skip 1 using (strcol(1) eq 'polynomial5' ? $2 : 1/0):3 w p pt 5 ps 2 title 'paper polynomial (degree 5)'
