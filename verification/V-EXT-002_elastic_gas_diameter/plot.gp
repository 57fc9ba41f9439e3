set terminal pngcairo size 700,450
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set title 'V-EXT-002: elastic-gas replicates'
set xlabel 'replicate'
set ylabel 'collisions'
plot casedir.'/V-EXT-002.csv' skip 1 using 1:2 with linespoints pt 7 title 'collisions per replicate'
