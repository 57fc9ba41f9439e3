load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set title cb_title('V-KT-005: Iddir-Arastoopour drag coefficient against the exact two-Maxwellian value')
set xlabel 'size pair, index 5(i-1)+j'
set ylabel 'drag coefficient, IA over exact two-Maxwellian'
set yrange [0:*]
set key bottom right
f = casedir.'/V-KT-005.csv'
plot f u (5*($1-1)+$2):3 w lp lt 1 t 'IA / exact', 0.75 w l lt 7 dt 2 t '3/4 (equal temperatures)'
