load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set logscale xy
# the rates and temperatures span less than a decade: 1-2-5 tick labels on the log axes
set format x '%g'
set format y '%g'
set xtics (20, 50, 75, 100, 150, 200, 300, 500)
set ytics (1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1)
f = casedir.'/V-LE-004.csv'
stats f every ::1 using 1 nooutput
nrates = STATS_records
# one shear rate (quick depth): give the x axis a range of its own
if (nrates == 1) {
  set xrange [STATS_min/1.5:STATS_min*1.5]
  unset logscale y
  set ytics autofreq
}
set key bottom right
set xlabel 'shear rate d{/Symbol g}/dt [1/s]'
set ylabel 'granular temperature {/Symbol q} [m^2/s^2]'
set title cb_title(sprintf('V-LE-004: steady simple shear against Lun et al. (1984), %d shear rate%s', nrates, nrates == 1 ? '' : 's'))
plot f every ::1 using 1:2:3 with yerrorbars lt 1 title 'DEM, mean ± 1 standard error', \
     '' every ::1 using 1:4 with linespoints lt 2 title 'Lun et al. (1984) at the measured restitution'
