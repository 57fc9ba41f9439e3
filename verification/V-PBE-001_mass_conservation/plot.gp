# V-PBE-001: mass conservation of the population balance, per number of sizes S and random trial.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set key center center
set logscale y
set format y cb_log
set xlabel 'number of agglomerate sizes S'
set ylabel 'relative to the gross rate (an exact 0 drawn at 10^{-20})'
set title cb_title('V-PBE-001: mass conservation of the population balance, random kernels (exact: 0)')
plot casedir.'/V-PBE-001.csv' using 1:(abs($3)+1e-20) with points lt 1 title 'primary mass rate |d/dt {/Symbol S}_i i n_i| over the gross rate', \
     '' using 1:($4+1e-20) with points lt 2 title 'event form against Eqs. 9-12 as printed, over the gross rate'
