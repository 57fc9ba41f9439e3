# V-RDEM-001: one particle's slip against the isolated terminal slip, by start position
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,520
set output casedir.'/'.caseid.'.png'
set title cb_title('V-RDEM-001: slip of one settling particle against the isolated terminal slip')
set key top left
set style data histograms
set style fill solid 0.6
set ylabel 'slip / isolated terminal slip - 1 [%]'
set xlabel "start position (fractions of a cell from a face) and the self-response correction of each run"
set yrange [-3:3]
set grid y
plot casedir.'/V-RDEM-001.csv' every ::1 using ($7*100):xtic(sprintf("(%s, %s, %s), correction %s", strcol(1), strcol(2), strcol(3), strcol(4))) lt 1 title 'slip error', \
     1 with lines lt 7 dt 2 title 'tolerance ±1 %', -1 with lines lt 7 dt 2 notitle
