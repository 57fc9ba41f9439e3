# make: cd benchmarks/results && gnuplot particle_collide_integrators.gp
set terminal pngcairo size 1100,500
set output 'particle_collide_integrators.png'
set datafile separator ','
set multiplot layout 1,2
set logscale xy
set xlabel 'CPU time per collision [us]'
set ylabel '|e - e_{ref}|'
set key bottom left font ',9'
f = 'particle_collide_integrators.csv'
do for [c in "0 1"] {
  set title (c eq "0" ? 'no cohesion' : 'with capillary cohesion')
  plot f skip 3 using (strcol(1) eq 'ForwardEuler' && strcol(3) eq c ? $7 : 1/0):9 w lp pt 7 title 'forward Euler', \
       f skip 3 using (strcol(1) eq 'SemiImplicitEuler' && strcol(3) eq c ? $7 : 1/0):9 w lp pt 5 title 'semi-implicit Euler', \
       f skip 3 using (strcol(1) eq 'VelocityVerlet' && strcol(3) eq c ? $7 : 1/0):9 w lp pt 9 title 'velocity Verlet', \
       f skip 3 using (strcol(1) eq 'Adaptive' && strcol(3) eq c ? $7 : 1/0):($9+1e-16) w lp pt 13 title 'adaptive (rel_tol 1e-4..1e-12)'
}
unset multiplot
