# V-CON-003: restitution error vs steps per contact time, per integrator, undamped and damped
set terminal pngcairo size 1000,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale xy
set xlabel 'steps per contact time N'
set ylabel '|e - e_{ref}|'
set key outside right
set title 'V-CON-003: restitution error (adaptive reference)'
f = casedir.'/V-CON-003.csv'
plot f skip 1 using ($1==0 && strcol(2) eq 'forward-euler' ? $4 : 1/0):6 w lp pt 7 title 'FE undamped', \
     f skip 1 using ($1==0 && strcol(2) eq 'semi-implicit-euler' ? $4 : 1/0):6 w lp pt 5 title 'SIE undamped', \
     f skip 1 using ($1==0 && strcol(2) eq 'velocity-verlet' ? $4 : 1/0):6 w lp pt 4 title 'VV undamped', \
     f skip 1 using ($1==1 && strcol(2) eq 'forward-euler' ? $4 : 1/0):6 w lp pt 6 title 'FE damped', \
     f skip 1 using ($1==1 && strcol(2) eq 'semi-implicit-euler' ? $4 : 1/0):6 w lp pt 13 title 'SIE damped', \
     f skip 1 using ($1==1 && strcol(2) eq 'velocity-verlet' ? $4 : 1/0):6 w lp pt 12 title 'VV damped', \
     [25:1600] 3e-5*(25/x)**3.5 dt 2 title 'N^{-3.5}', [25:1600] 8e-4*(25/x)**1.25 dt 3 title 'N^{-1.25}'
