load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set key top left
set xlabel 'total solids fraction {/Symbol f}'
set ylabel 'dimensionless drag F (Stokes drag = 1)'
set title cb_title('V-KT-001: BSO/Hill-Koch-Ladd drag against solids fraction, designed jump at {/Symbol f} = 0.01')
f = casedir.'/V-KT-001.csv'
plot f u 1:($2==0.1?$3:1/0) w l lt 1 t 'Re = 0.1', f u 1:($2==1?$3:1/0) w l lt 2 t 'Re = 1', f u 1:($2==10?$3:1/0) w l lt 3 t 'Re = 10'
