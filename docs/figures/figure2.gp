# Figure 2 of Kellogg et al. (2023) at paper scale, from one `cohbench shear` run folder:
# (a) the shear rate and (b) the granular temperature against time, plus (c) the agglomerate
# state (fraction of particles in singlets and the largest agglomerate).
# Usage: gnuplot -e "run='runs/r0'; out='docs/figures/figure2_paper_scale.png'" docs/figures/figure2.gp
if (!exists("run")) run = 'runs/r0'
if (!exists("out")) out = 'figure2.png'
f = run.'/timeseries.csv'
set terminal pngcairo size 1000,900 font ",11"
set output out
set datafile separator ','
set datafile commentschars '#'
set multiplot layout 3,1 title 'Oscillating shear flow, 471 cohesive particles (Table 1), '.run
set lmargin 12
unset xlabel
set ylabel 'shear rate [1/s]'
set yrange [0:250]
plot f every ::1 using 1:2 with steps lw 2 notitle
set ylabel 'theta [m^2/s^2]'
set logscale y
set key bottom right
set format y '10^{%T}'
set autoscale y
plot f every ::1 using 1:3 with lines lw 1 title 'theta = <C^2>/3 about the imposed profile', \
     f every ::1 using 1:5 with lines lw 1 title 'theta about the measured profile'
unset logscale y
set key bottom right
set format y '%g'
set ylabel 'particles'
set xlabel 't [s]'
set yrange [0:480]
set key center right
plot f every ::1 using 1:9 with lines lw 1.5 title 'in singlets (n_1)', \
     f every ::1 using 1:8 with lines lw 1.5 title 'largest agglomerate'
unset multiplot
