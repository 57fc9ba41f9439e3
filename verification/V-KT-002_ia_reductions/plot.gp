load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set title cb_title('V-KT-002: Iddir-Arastoopour closures reduce to Lun et al. (1984) for one size')
set logscale xy
set format x cb_log
set format y cb_log
set key top left
set xlabel 'Lun et al. (1984), one size'
set ylabel 'Iddir-Arastoopour, reduced to one size'
f = casedir.'/V-KT-002.csv'
plot f u 4:3 w p pt 7 lt 1 t 'collisional pressure P_c [Pa]', f u 6:(-$5) w p pt 6 lt 2 t 'collisional dissipation -N [W/m^3]', x w l lt 8 t 'equality y = x'
