set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale x
set xlabel 'steps per contact time t_c/dt'
set ylabel 'theta [m^2/s^2]'
set title 'V-LE-005: steady-shear temperature against dt'
plot casedir.'/V-LE-005.csv' every ::1 using (strcol(1) eq 'semi-implicit-euler' ? $2 : 1/0):4:5 with yerrorbars pt 7 title 'semi-implicit Euler', \
     '' every ::1 using (strcol(1) eq 'velocity-verlet' ? $2*1.05 : 1/0):4:5 with yerrorbars pt 5 title 'velocity Verlet'
