# V-CON-001: contact time and maximum overlap vs impact speed, simulation vs Hertz theory.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,500
set output casedir.'/'.caseid.'.png'
set logscale xy
set format x cb_log
set format y cb_log
set xlabel 'impact speed v [m/s]'
set ylabel 'contact time t_c [s],  maximum overlap {/Symbol d}_{max} [m]'
set key bottom right
set title cb_title('V-CON-001: undamped Hertz impact, simulation on theory (t_c ∝ v^{-1/5}, {/Symbol d}_{max} ∝ v^{4/5})')
plot casedir.'/V-CON-001.csv' skip 1 using 1:3 with points lt 1 title 'contact time t_c, simulation', \
     '' skip 1 using 1:4 with lines lt 1 title 'contact time, Hertz: t_c = 2.9432 {/Symbol d}_{max}/v', \
     '' skip 1 using 1:5 with points lt 2 title 'maximum overlap {/Symbol d}_{max}, simulation', \
     '' skip 1 using 1:6 with lines lt 2 title 'maximum overlap, Hertz theory'
