# Figure 2 of Kellogg et al. (2023): (a) shear rate and (b) granular temperature vs time.
# The runner passes casedir and caseid.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,700
set output casedir.'/'.caseid.'.png'
set multiplot layout 2,1 title cb_title(caseid.': oscillating shear flow with capillary cohesion (Figure 2)')
set lmargin 12
set ylabel 'shear rate d{/Symbol g}/dt [1/s]'
set yrange [0:250]
unset xlabel
plot casedir.'/'.caseid.'.csv' using 1:2 with steps lt 1 lw 2 title '(a) imposed shear rate'
set ylabel 'granular temperature T [J]'
set xlabel 'time t [s]'
set autoscale y
set format y '%.1t×10^{%T}'
plot casedir.'/'.caseid.'.csv' using 1:4 with lines lt 2 title '(b) granular temperature T = m⟨C^2⟩/3'
unset multiplot
