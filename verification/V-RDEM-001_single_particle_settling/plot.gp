# V-RDEM-001: one particle's slip against the isolated terminal slip, by start position
set terminal pngcairo size 800,520 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top left
set style data histograms
set style fill solid 0.6
set ylabel 'slip / isolated terminal slip - 1 [%]'
set xlabel 'run (start position; the last bar of the default depth: correction off)'
set yrange [-3:3]
set grid y
plot 'V-RDEM-001.csv' every ::1 using ($7*100):xtic(sprintf("%s,%s,%s %s", strcol(1), strcol(2), strcol(3), strcol(4))) title 'slip error', \
     1 with lines lt 0 title '+-1 % (bound)', -1 with lines lt 0 notitle
