# V-GAS-001: manufactured solution of the gas solver with variable eps_g
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top left
set logscale xy
set xlabel 'h [m]'
set ylabel 'RMS error of u [m/s]'
plot '< grep -E "^space\+time,heun," V-GAS-001.csv' using 4:6 with linespoints title 'Heun (SSP-RK2)', \
     '< grep -E "^space\+time,euler," V-GAS-001.csv' using 4:6 with linespoints title 'Euler', \
     x**2 * 0.35 with lines dt 2 title 'h^2', x * 0.066 with lines dt 3 title 'h'
