set terminal pngcairo size 800,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale xy
set format y '%.0e'
set key bottom left
set xlabel 'z = v_c^2/(4 sigma^2)'
set ylabel '<e_eff>/e_int, relative difference'
f = casedir.'/V-KT-003.csv'
plot f u 1:($2/0.9) w l t 'closed form', f u 1:($3/0.9) w p pt 6 t 'QAGIU quadrature', f u 1:($4>0?$4:1e-17) w lp t '|closed - quad|/quad'
