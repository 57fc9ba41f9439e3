# V-PBE-003: Pure breakage to singlets
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set logscale y
set xlabel 'alpha M t'
set ylabel 'relative error'
plot 'V-PBE-003.csv' using 1:($5+1e-20) with points title 'rel. error'
