load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 700,450
set output casedir.'/'.caseid.'.png'
set title cb_title('V-EXT-002: collisions in each elastic-gas replicate')
set xlabel 'replicate number'
set xtics 1
set ylabel 'collisions counted in the run'
plot casedir.'/V-EXT-002.csv' skip 1 using 1:2 with linespoints pt 7 title 'collisions per replicate'
