set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set xlabel 'pair index 5(i-1)+j'
set ylabel 'IA / exact-Maxwellian'
set yrange [0:*]
f = casedir.'/V-KT-005.csv'
plot f u (5*($1-1)+$2):3 w lp pt 7 t 'drag coefficient', 0.75 w l dt 2 t '3/4 (equal T)'
