# Figure 4 (Kellogg et al. 2023): DEM (points, 95 % intervals) and continuum (lines).
# Written by cohbench figure4; run `gnuplot figure4.gp` in this folder.
set terminal pngcairo size 900,640 enhanced font 'Sans,10'
set datafile separator ','
set datafile commentschars '#'
set key outside right noenhanced
set xlabel 'total solids fraction {/Symbol e}_s'
set offsets graph 0.03, graph 0.03, 0, 0
S = 5
lo(x) = x > 0 ? x : 1e-6
set output 'figure4a.png'
set title '(a) fraction of particles in each size'
set ylabel '{/Symbol f}_i'
set logscale y
set format y '10^{%L}'
plot for [k=1:S] 'figure4_dem.csv' using 1:(column(3*k-1)):(lo(column(3*k))):(column(3*k+1)) with yerrorbars lc k pt 7 title sprintf('DEM i = %d', k), \
     for [k=1:S] 'figure4_continuum.csv' using 1:(column(1+k)) with lines lc k lw 2 title sprintf('continuum i = %d', k)
unset logscale y
set format y '%g'
set output 'figure4b.png'
set title '(b) entrainment flux'
set ylabel 'J [kg m^{-2} s^{-1}]'
plot for [k=1:S] 'figure4_dem.csv' using 1:(column(3*S+3*k-1)):(column(3*S+3*k)):(column(3*S+3*k+1)) with yerrorbars lc k pt 7 title sprintf('DEM J_%d', k), \
     'figure4_dem.csv' using 1:(column(6*S+2)):(column(6*S+3)):(column(6*S+4)) with yerrorbars lc rgb 'black' pt 5 title 'DEM J total', \
     for [k=1:S] 'figure4_continuum.csv' using 1:(column(S+1+k)) with lines lc k lw 2 title sprintf('continuum J_%d', k), \
     'figure4_continuum.csv' using 1:(column(2*S+2)) with lines lc rgb 'black' lw 2 title 'continuum J total'
