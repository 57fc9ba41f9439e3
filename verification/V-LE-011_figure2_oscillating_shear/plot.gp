# Figure 2 of Kellogg et al. (2023): (a) shear rate and (b) granular temperature vs time.
# The runner passes casedir and caseid.
set terminal pngcairo size 900,700 font ",11"
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set multiplot layout 2,1 title 'Oscillating shear flow (cohesive), '.caseid
set ylabel 'shear rate [1/s]'
set yrange [0:250]
unset xlabel
plot casedir.'/'.caseid.'.csv' using 1:2 with steps lw 2 title '(a) shear rate'
set ylabel 'T [J]'
set xlabel 't [s]'
set autoscale y
set format y '%.1e'
plot casedir.'/'.caseid.'.csv' using 1:4 with lines lw 1.5 title '(b) granular temperature T = m<C^2>/3'
unset multiplot
