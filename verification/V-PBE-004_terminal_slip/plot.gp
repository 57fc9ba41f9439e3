# V-PBE-004: single-size terminal slip and the drag branch at phi = 0.01.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set key center left
set xlabel 'solids fraction {/Symbol e}_s'
set ylabel 'terminal slip u_g - u_1 [m/s]'
set title cb_title('V-PBE-004: steady slip of one size, ODE against the root of the drag balance')
plot casedir.'/V-PBE-004.csv' using 1:2 with linespoints lt 1 title 'steady slip of the riser ODE', \
     '' using 1:3 with points lt 2 pt 6 ps 1.6 title 'root of the drag balance (App. A drag = weight)'
