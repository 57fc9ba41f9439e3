# V-PBE-002: Smoluchowski constant-kernel aggregation
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set logscale y
set xlabel 'k'
set ylabel 'relative error'
plot 'V-PBE-002.csv' using 2:5 with points title 'rel. error n_k'
