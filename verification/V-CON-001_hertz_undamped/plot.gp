# V-CON-001: contact time and maximum overlap vs impact speed, simulation vs Hertz theory
set terminal pngcairo size 900,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale xy
set xlabel 'impact speed v [m/s]'
set ylabel 't_c [s]  /  delta_{max} [m]'
set key top right
set title 'V-CON-001: undamped Hertz impact (t_c ~ v^{-1/5}, delta_{max} ~ v^{4/5})'
plot casedir.'/V-CON-001.csv' skip 1 using 1:3 with points pt 7 title 't_c simulation', \
     '' skip 1 using 1:4 with lines title 't_c = 2.9432 delta_{max}/v', \
     '' skip 1 using 1:5 with points pt 5 title 'delta_{max} simulation', \
     '' skip 1 using 1:6 with lines title 'delta_{max} theory'
