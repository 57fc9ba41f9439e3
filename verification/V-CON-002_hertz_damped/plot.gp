# V-CON-002: restitution vs impact speed for several e_int, clipped and tensile damping force
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,500
set output casedir.'/'.caseid.'.png'
set logscale x
set format x cb_log
set xlabel 'impact speed v [m/s]'
set ylabel 'coefficient of restitution e = v_{out}/v'
set key center right
set title cb_title('V-CON-002: damped Hertz impact, {/Symbol d}^{1/4} damping: e independent of v')
plot casedir.'/V-CON-002.csv' skip 1 using 2:3 with points lt 1 title 'simulation, damping force clipped at 0', \
     '' skip 1 using 2:4 with points lt 2 pt 6 title 'simulation, tensile damping (Table 2 as printed)', \
     '' skip 1 using 2:1:($2/3):($2*3) with xerrorbars lt 3 pt 0 title 'input e_{int} (at each speed)'
