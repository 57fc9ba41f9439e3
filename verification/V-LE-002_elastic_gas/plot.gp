set terminal pngcairo size 900,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set multiplot layout 1,2 title 'V-LE-002: elastic gas'
set xlabel 't [s]'
set ylabel 'E(t)/E(0)'
plot casedir.'/V-LE-002.csv' every ::1 using 1:3 with lines title 'energy'
set ylabel 'collisions'
plot casedir.'/V-LE-002.csv' every ::1 using 1:4 with lines title 'contact onsets'
unset multiplot
