load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set title cb_title('V-KT-003: mean effective restitution, closed form against quadrature')
set logscale xy
set format x cb_log
set format y cb_log
set key center left
set xlabel 'z = v_c^2/(4 {/Symbol s}^2)'
set ylabel 'mean restitution ⟨e_{eff}⟩/e_{int}, or relative difference'
f = casedir.'/V-KT-003.csv'
plot f u 1:($2/0.9) w l lt 1 t '⟨e_{eff}⟩/e_{int}, closed form', f u 1:($3/0.9) w p lt 2 pt 6 t '⟨e_{eff}⟩/e_{int}, QAGIU quadrature', f u 1:($4>0?$4:1e-17) w lp lt 3 t 'relative difference |closed - quadrature|/quadrature (0 drawn at 10^{-17})'
