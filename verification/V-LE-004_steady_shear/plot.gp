set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale xy
set xlabel 'shear rate [1/s]'
set ylabel 'theta [m^2/s^2]'
set title 'V-LE-004: steady simple shear vs Lun et al. (1984)'
plot casedir.'/V-LE-004.csv' every ::1 using 1:2:3 with yerrorbars pt 7 title 'DEM', \
     '' every ::1 using 1:4 with linespoints title 'Lun 1984'
