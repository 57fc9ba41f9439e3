set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale y
set xlabel 'offset / L'
set ylabel 'max |F_{list} - F_{brute}| / max |F|'
set title 'V-LE-001: Lees-Edwards list forces vs brute-force image sum'
plot casedir.'/V-LE-001.csv' skip 0 using 2:($3>0?$3:1e-17) every ::1 with points pt 7 title 'configurations'
