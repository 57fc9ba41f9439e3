set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set key top left
set xlabel 'total solids fraction phi'
set ylabel 'F (Stokes = 1)'
set title 'BSO/HKL drag: designed jump at phi = 0.01'
f = casedir.'/V-KT-001.csv'
plot f u 1:($2==0.1?$3:1/0) w l t 'Re = 0.1', f u 1:($2==1?$3:1/0) w l t 'Re = 1', f u 1:($2==10?$3:1/0) w l t 'Re = 10'
