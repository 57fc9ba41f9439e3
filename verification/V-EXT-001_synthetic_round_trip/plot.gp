# V-EXT-001: coverage of the bootstrap intervals per pair (columns of V-EXT-001.csv)
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,500
set output casedir.'/'.caseid.'.png'
set title cb_title('V-EXT-001: coverage of 95% percentile-bootstrap CIs (10 replicates)')
set xlabel 'size pair i-j'
set ylabel 'fraction of replicates whose 95 % CI covers the truth'
set yrange [0.7:1.0]
set key bottom right
set xrange [-0.5:5.5]
set xtics ('1-1' 0, '1-2' 1, '1-3' 2, '2-2' 3, '2-3' 4, '3-3' 5)
plot casedir.'/V-EXT-001.csv' skip 1 using ($1-0.1):6 with points pt 7 ps 1.5 title 'critical agglomeration speed v_{a,crit}', \
     '' skip 1 using 1:9 with points pt 5 ps 1.5 title 'critical breakage speed v_{b,crit}', \
     '' skip 1 using ($1+0.1):12 with points pt 9 ps 1.5 title 'collision diameter d_{ij}', \
     0.95 with lines lt 7 dt 2 title 'nominal 0.95', 0.904 with lines lt 8 dt 3 title 'predicted 0.904 (percentile bootstrap, R = 10)'
