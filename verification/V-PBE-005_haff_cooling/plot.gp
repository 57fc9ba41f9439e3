# V-PBE-005: Homogeneous cooling (Haff's law)
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set logscale xy
set xlabel 't/tau'
set ylabel 'theta [m^2/s^2]'
plot 'V-PBE-005.csv' using 2:3 with points title 'ODE', '' using 2:4 with lines title 'Haff'
