# V-EXT-001: coverage of the bootstrap intervals per pair (columns of V-EXT-001.csv)
set terminal pngcairo size 900,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set title 'V-EXT-001: coverage of 95% percentile-bootstrap CIs (10 replicates)'
set xlabel 'pair'
set ylabel 'coverage'
set yrange [0.7:1.0]
set key bottom right
set xtics ('1-1' 0, '1-2' 1, '1-3' 2, '2-2' 3, '2-3' 4, '3-3' 5)
plot casedir.'/V-EXT-001.csv' skip 1 using ($1-0.1):6 with points pt 7 ps 1.5 title 'v_{a,crit}', \
     '' skip 1 using 1:9 with points pt 5 ps 1.5 title 'v_{b,crit}', \
     '' skip 1 using ($1+0.1):12 with points pt 9 ps 1.5 title 'd_{ij}', \
     0.95 with lines dt 2 title 'nominal 0.95', 0.904 with lines dt 3 title 'predicted 0.904'
