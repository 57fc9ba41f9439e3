# V-EXT-004: bias of the pooled (paper) recipe vs the temperature ratio of the oscillation
set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set title 'V-EXT-004: bias of one time-averaged T (paper recipe)'
set xlabel 'theta_{hi} / theta_{lo}'
set ylabel 'estimate / truth - 1'
set logscale x
set grid
set key top left
set arrow from 7.111,graph 0 to 7.111,graph 1 nohead dt 2
plot casedir.'/V-EXT-004.csv' skip 1 using 1:2 with linespoints pt 7 title 'v_{a,crit}', \
     '' skip 1 using 1:3 with linespoints pt 5 title 'v_{b,crit}', \
     '' skip 1 using 1:4 with linespoints pt 9 title 'd_{11}'
