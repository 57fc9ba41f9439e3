# Figure 4 (continuum curves), written by cohbench riser-continuum --sweep --out DIR
set terminal pngcairo size 1200,480 enhanced font 'Sans,10'
set output 'figure4_continuum.png'
set datafile separator ','
set datafile commentschars '#'
set key autotitle columnhead noenhanced outside right
set multiplot layout 1,2
set title '(a) fraction of particles in each size'
set xlabel 'total solids fraction {/Symbol e}_s'
set ylabel '{/Symbol f}_i'
set logscale y
plot for [k=2:6] 'riser_continuum_sweep.csv' using 1:k with linespoints lw 2
unset logscale y
set title '(b) entrainment flux'
set ylabel 'J [kg m^{-2} s^{-1}]'
plot for [k=7:12] 'riser_continuum_sweep.csv' using 1:k with linespoints lw 2
unset multiplot
