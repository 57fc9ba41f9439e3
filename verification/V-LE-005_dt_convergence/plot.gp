set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale x
set xrange [7:70]
set xlabel 'steps per contact time t_c/dt'
set ylabel 'ratio to t_c/50'
set key top right
set title 'V-LE-005: steady-shear theta and collision rate against dt (paired replicas, 1 stderr)'
plot casedir.'/V-LE-005.csv' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2 : 1/0):5:6 with yerrorbars pt 7 title 'theta, semi-implicit Euler', \
     '' every ::1 using (strcol(1) eq 'velocity-verlet' ? $2*1.04 : 1/0):5:6 with yerrorbars pt 5 title 'theta, velocity Verlet', \
     '' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2*0.96 : 1/0):9:10 with yerrorbars pt 6 title 'collision rate, SIE', \
     '' every ::1 using (strcol(1) eq 'velocity-verlet' ? $2*1.08 : 1/0):9:10 with yerrorbars pt 4 title 'collision rate, VV', \
     '' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2 : 1/0):7 with linespoints lt 0 title 'theta predicted from e(dt) (Lun)'
