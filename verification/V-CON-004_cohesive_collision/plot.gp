# V-CON-004: e_eff(v) with capillary cohesion vs the square-well closure
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,500
set output casedir.'/'.caseid.'.png'
set logscale x
set format x '%g'
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)
set xlabel 'impact speed over critical sticking speed v / v_{crit}'
set ylabel 'effective restitution e_{eff}'
set key bottom right
set title cb_title('V-CON-004: effective restitution of a head-on collision with capillary cohesion')
plot casedir.'/V-CON-004.csv' skip 1 using 1:2 w p pt 7 lt 1 title 'simulation (adaptive integrator)', \
     '' skip 1 using 1:3 w l lt 2 lw 2 title 'Eq. 23, D_{well} from Eq. 25', \
     '' skip 1 using 1:4 w l lt 3 dt 2 title 'e_0 (restitution without cohesion)'
