# V-RDEM-002: frozen random array, mean drag / App. A at the mean slip
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,520
set output casedir.'/'.caseid.'.png'
set title cb_title('V-RDEM-002: mean drag on a frozen random array against App. A')
set style data histograms
set style fill solid 0.6
set ylabel 'mean drag / App. A drag F({/Symbol e}_s, Re)'
set yrange [0.9:1.1]
set grid y
set xlabel "solids fraction of the array; {/Symbol f} in the drag law (local: each particle's filtered {/Symbol f})"
plot casedir.'/V-RDEM-002.csv' every ::1 using 7:xtic(sprintf("{/Symbol e}_s = %s, {/Symbol f} %s", strcol(1), strcol(2))) lt 1 title 'drag ratio', \
     1.02 with lines lt 7 dt 2 title 'tolerance ±2 %', 0.98 with lines lt 7 dt 2 notitle
