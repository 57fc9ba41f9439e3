# V-MMS-001: Manufactured solution of the full riser ODE system
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set logscale xy
set xlabel 'h [s]'
set ylabel 'error'
plot '< grep -E "^(euler|rk4)," V-MMS-001.csv' using 3:4 with linespoints title 'fixed-step error (euler, rk4)'
