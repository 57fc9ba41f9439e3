set terminal pngcairo size 700,450
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set title 'V-EXT-005: collision accounting (0 = cohesion off, 1 = on)'
set xlabel 'cohesion'
set ylabel 'count'
set xrange [-0.5:1.5]
set xtics 1
set style fill solid 0.5
set boxwidth 0.2
plot casedir.'/V-EXT-005.csv' skip 1 using ($1-0.2):4 with boxes title 'engine contact onsets', \
     '' skip 1 using 1:2 with boxes title 'collision onsets', \
     '' skip 1 using ($1+0.2):3 with boxes title 'counted collisions'
