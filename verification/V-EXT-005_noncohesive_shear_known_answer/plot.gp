load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 700,450
set output casedir.'/'.caseid.'.png'
set title cb_title('V-EXT-005: three collision counts of the same run, cohesion off and on')
set xlabel 'capillary cohesion'
set ylabel 'number of events in the run'
set xrange [-0.5:1.5]
set xtics ('off' 0, 'on' 1)
set style fill solid 0.5
set boxwidth 0.2
set key below
set yrange [0:*]
plot casedir.'/V-EXT-005.csv' skip 1 using ($1-0.2):4 with boxes title 'contact onsets seen by the DEM engine', \
     '' skip 1 using 1:2 with boxes title 'collision onsets (extraction)', \
     '' skip 1 using ($1+0.2):3 with boxes title 'collisions counted by the recipe'
