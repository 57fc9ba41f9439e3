# V-EXT-004: bias of the pooled (paper) recipe vs the temperature ratio of the oscillation
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set title cb_title('V-EXT-004: bias of the paper recipe (one time-averaged T) against the temperature ratio')
set xlabel 'temperature ratio of the oscillation {/Symbol q}_{hi} / {/Symbol q}_{lo}'
set ylabel 'relative bias, estimate / truth - 1'
set logscale x
set format x '%g'
set xtics (1, 2, 3, 5, 7.11, 10, 16, 25)
set grid
set key top left
set arrow from 7.111,graph 0 to 7.111,graph 1 nohead dt 2
set label 'Figure 2 shear: (200/75)^2' at 7.4,graph 0.6 left
plot casedir.'/V-EXT-004.csv' skip 1 using 1:2 with linespoints pt 7 title 'critical agglomeration speed v_{a,crit}', \
     '' skip 1 using 1:3 with linespoints pt 5 title 'critical breakage speed v_{b,crit}', \
     '' skip 1 using 1:4 with linespoints pt 9 title 'collision diameter d_{11}'
