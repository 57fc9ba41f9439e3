load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set logscale y
set key below
set format y cb_log
set xlabel 'Lees-Edwards offset / box length L'
set ylabel 'max |F_{list} - F_{brute}| / max |F| (0 drawn at 10^{-17})'
set title cb_title('V-LE-001: Lees-Edwards list forces vs brute-force image sum')
plot casedir.'/V-LE-001.csv' skip 0 using 2:($3>0?$3:1e-17) every ::1 with points pt 7 lt 1 title 'one random configuration'
