# V-CON-003: restitution error vs steps per contact time, per integrator, undamped and damped
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 1000,500
set output casedir.'/'.caseid.'.png'
set logscale xy
set format x cb_log
set format y cb_log
set xlabel 'steps per contact time N'
set ylabel 'restitution error |e - e_{ref}|'
set key outside right
set title cb_title('V-CON-003: restitution error against steps per contact time (reference: adaptive integrator)')
f = casedir.'/V-CON-003.csv'
plot f skip 1 using ($1==0 && strcol(2) eq 'forward-euler' ? $4 : 1/0):6 w lp pt 7 title 'forward Euler, undamped', \
     f skip 1 using ($1==0 && strcol(2) eq 'semi-implicit-euler' ? $4 : 1/0):6 w lp pt 5 title 'semi-implicit Euler, undamped', \
     f skip 1 using ($1==0 && strcol(2) eq 'velocity-verlet' ? $4 : 1/0):6 w lp pt 4 title 'velocity Verlet, undamped', \
     f skip 1 using ($1==1 && strcol(2) eq 'forward-euler' ? $4 : 1/0):6 w lp pt 6 title 'forward Euler, damped', \
     f skip 1 using ($1==1 && strcol(2) eq 'semi-implicit-euler' ? $4 : 1/0):6 w lp pt 13 title 'semi-implicit Euler, damped', \
     f skip 1 using ($1==1 && strcol(2) eq 'velocity-verlet' ? $4 : 1/0):6 w lp pt 12 title 'velocity Verlet, damped', \
     [25:1600] 3e-5*(25/x)**3.5 lt 7 dt 2 title 'slope N^{-3.5}', [25:1600] 8e-4*(25/x)**1.25 lt 8 dt 3 title 'slope N^{-1.25}'
