# make: cd benchmarks/results && gnuplot particle_capillary_surrogates.gp
set terminal pngcairo size 800,500
set output 'particle_capillary_surrogates.png'
set datafile separator ','
set logscale xy
set xlabel 'cost per evaluation [ns, CPU]'
set ylabel 'max relative error on [D_min, D_r]'
set title 'capillary force: exact vs surrogates'
set key bottom left
plot 'particle_capillary_surrogates.csv' skip 3 using (strcol(1) eq 'sqrt-chebyshev' ? $3 : 1/0):4:2 with labels offset 1,1 notitle, \
     '' skip 3 using (strcol(1) eq 'sqrt-chebyshev' ? $3 : 1/0):4 w lp pt 7 title 'sqrt-chebyshev (label: degree)', \
     '' skip 3 using (strcol(1) eq 'polynomial5' ? $3 : 1/0):4 w p pt 5 ps 2 title 'paper polynomial5'
