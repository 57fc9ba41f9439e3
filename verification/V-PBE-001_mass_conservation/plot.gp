# V-PBE-001: Mass conservation of the population balance
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set logscale y
set xlabel 'S'
set ylabel 'relative error'
plot 'V-PBE-001.csv' using 1:(abs($3)+1e-20) with points title 'relative mass rate', '' using 1:($4+1e-20) with points title 'event form - literal'
