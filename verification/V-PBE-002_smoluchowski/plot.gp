# V-PBE-002: Smoluchowski constant-kernel aggregation: the solution n_k(tau) beside its error.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 1100,480
set output casedir.'/'.caseid.'.png'
f = casedir.'/V-PBE-002.csv'
set multiplot layout 1,2 title cb_title('V-PBE-002: constant-kernel aggregation from a monodisperse start, S = 80 sizes')
set logscale y
set format y cb_log
set xlabel 'agglomerate size k [primaries]'
set xtics 1
set ylabel 'number density n_k [m^{-3}]'
set key bottom left
set title '(a) n_k: ODE (points), Smoluchowski solution (lines)'
plot for [t in '0.5 1 2 4'] f using ($1 == t+0 ? $2 : 1/0):4 with lines lt (t eq '0.5' ? 1 : t eq '1' ? 2 : t eq '2' ? 3 : 4) title '{/Symbol t} = '.t, \
     for [t in '0.5 1 2 4'] f using ($1 == t+0 ? $2 : 1/0):3 with points lt (t eq '0.5' ? 1 : t eq '1' ? 2 : t eq '2' ? 3 : 4) notitle
set ylabel 'relative error of n_k'
set key center left
set title '(b) relative error (tolerance 10^{-7})'
plot for [t in '0.5 1 2 4'] f using ($1 == t+0 ? $2 : 1/0):($5+1e-20) with linespoints lt (t eq '0.5' ? 1 : t eq '1' ? 2 : t eq '2' ? 3 : 4) title '{/Symbol t} = '.t, \
     1e-7 with lines lt 7 dt 2 title 'tolerance'
unset multiplot
