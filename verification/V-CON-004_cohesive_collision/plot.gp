# V-CON-004: e_eff(v) with capillary cohesion vs the square-well closure
set terminal pngcairo size 900,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale x
set xlabel 'v / v_{crit}'
set ylabel 'e_{eff}'
set key bottom right
set title 'V-CON-004: head-on collision with capillary cohesion'
plot casedir.'/V-CON-004.csv' skip 1 using 1:2 w p pt 7 title 'simulation (adaptive)', \
     '' skip 1 using 1:3 w l lw 2 title 'Eq. 23, D_{well} from Eq. 25', \
     '' skip 1 using 1:4 w l dt 2 title 'e_0 (no cohesion)'
