set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set key top left
set xlabel 'x = B^2/(A D)'
set ylabel 'exact / printed (truncated after B^4)'
f = casedir.'/V-KT-004.csv'
plot f u 3:5 w p pt 7 t 'R2 (drag)', f u 3:7 w p pt 5 t 'R5 (exchange)', f u 3:8 w p pt 9 t 'R1 (dissipation)'
