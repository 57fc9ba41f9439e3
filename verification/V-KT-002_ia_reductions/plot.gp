set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale xy
set key top left
set xlabel 'Lun et al. (1984)'
set ylabel 'Iddir-Arastoopour, one size'
f = casedir.'/V-KT-002.csv'
plot f u 4:3 w p pt 7 t 'P_c [Pa]', f u 6:(-$5) w p pt 6 t '-N [W/m^3]', x w l lc rgb 'gray' t 'y = x'
