# V-PBE-004: Single-size terminal slip and the drag branch at phi = 0.01
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set xlabel 'eps_s'
set ylabel 'slip u_g - u_1 [m/s]'
plot 'V-PBE-004.csv' using 1:2 with linespoints title 'ODE steady slip', '' using 1:3 with points pt 6 title 'root of the drag balance'
