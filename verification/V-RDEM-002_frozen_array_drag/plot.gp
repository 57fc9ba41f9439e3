# V-RDEM-002: frozen random array, mean drag / App. A at the mean slip
set terminal pngcairo size 800,520 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set style data histograms
set style fill solid 0.6
set ylabel 'mean drag / App. A F(eps_s, Re) drag'
set yrange [0.9:1.1]
set grid y
plot 'V-RDEM-002.csv' every ::1 using 7:xtic(sprintf("%s %s", strcol(1), strcol(2))) title 'drag ratio', \
     1.02 with lines lt 0 title '+-2 % (bound)', 0.98 with lines lt 0 notitle
