load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set logscale x
set format x '%g'
set xtics (7, 10, 15, 25, 50, 70)
set xrange [7:70]
set xlabel 'steps per contact time t_c/dt'
set ylabel 'ratio to the value at t_c/dt = 50'
set key top right
set title cb_title('V-LE-005: steady-shear {/Symbol q} and collision rate against the time step (± 1 std. error)')
plot casedir.'/V-LE-005.csv' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2 : 1/0):5:6 with yerrorbars pt 7 lt 1 title '{/Symbol q}, semi-implicit Euler', \
     '' every ::1 using (strcol(1) eq 'velocity-verlet' ? $2*1.04 : 1/0):5:6 with yerrorbars pt 5 lt 2 title '{/Symbol q}, velocity Verlet', \
     '' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2*0.96 : 1/0):9:10 with yerrorbars pt 6 lt 1 title 'collision rate, semi-implicit Euler', \
     '' every ::1 using (strcol(1) eq 'velocity-verlet' ? $2*1.08 : 1/0):9:10 with yerrorbars pt 4 lt 2 title 'collision rate, velocity Verlet', \
     '' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2 : 1/0):7 with linespoints lt 7 dt 2 title '{/Symbol q} predicted from e(dt) (Lun)'
