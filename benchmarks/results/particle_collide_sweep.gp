# e_eff(v): head-on DEM collision vs the square-well closure (Eqs. 23, 25)
# make: build/particle/cohbench collide --sweep --points 30 --out DIR (then copied here); cd benchmarks/results && gnuplot particle_collide_sweep.gp
set terminal pngcairo size 900,600
set output 'particle_collide_sweep.png'
set datafile separator ','
set key bottom right
set logscale x
set xlabel 'impact speed v / v_{crit}'
set ylabel 'effective restitution e_{eff}'
set grid
plot 'particle_collide_sweep.csv' using 2:3 skip 0 with points pt 7 title 'simulation (adaptive)', \
     '' using 2:4 with lines lw 2 title 'Eq. 23, D_{well} from Eq. 25, e_{int} (scene)', \
     '' using 2:5 with lines dt 2 lw 2 title 'Eq. 23 with e_{int} = e_0 (no-cohesion restitution)'
