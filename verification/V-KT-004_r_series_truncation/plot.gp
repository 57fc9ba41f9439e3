load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set title cb_title('V-KT-004: truncated R series against the exact integrals, 25 size pairs of the riser')
set key top left
set xlabel 'series variable x = B^2/(A D)'
set ylabel 'exact / printed series (truncated after B^4)'
f = casedir.'/V-KT-004.csv'
plot f u 3:5 w p pt 7 lt 1 t 'R_2 (drag)', f u 3:7 w p pt 5 lt 2 t 'R_5 (energy exchange)', f u 3:8 w p pt 9 lt 3 t 'R_1 (dissipation)'
