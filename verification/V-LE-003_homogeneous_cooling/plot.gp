set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale y
set xlabel 't [s]'
set ylabel 'theta [m^2/s^2]'
set title 'V-LE-003: homogeneous cooling vs Haff law'
plot casedir.'/V-LE-003.csv' every ::1 using 1:2 with points pt 7 ps 0.5 title 'DEM', \
     '' every ::1 using 1:3 with lines lw 2 title 'Haff (Lun 1984 rate)'
