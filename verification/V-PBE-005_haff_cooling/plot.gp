# V-PBE-005: homogeneous cooling of the riser ODE against Haff's law: the solution beside its error.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 1100,480
set output casedir.'/'.caseid.'.png'
f = casedir.'/V-PBE-005.csv'
set multiplot layout 1,2 title cb_title("V-PBE-005: homogeneous cooling against Haff's law")
set logscale xy
set format x '%g'
set xtics (0.2, 0.5, 1, 2, 5, 10, 20, 50)
set format y cb_log
set xlabel 'time over the Haff time t/{/Symbol t}'
set ylabel 'granular temperature {/Symbol q} [m^2/s^2]'
set key bottom left
set title "(a) {/Symbol q}(t): ODE (points), Haff's law (lines)"
plot f using ($1 == 0.97 ? $2 : 1/0):4 with lines lt 1 title 'e = 0.97', f using ($1 == 0.97 ? $2 : 1/0):3 with points lt 1 notitle, \
     f using ($1 == 0.8 ? $2 : 1/0):4 with lines lt 2 title 'e = 0.8', f using ($1 == 0.8 ? $2 : 1/0):3 with points lt 2 notitle
set ylabel 'relative error of {/Symbol q}'
set key center left
set title '(b) relative error (tolerance 10^{-7})'
plot f using ($1 == 0.97 ? $2 : 1/0):($5+1e-20) with linespoints lt 1 title 'e = 0.97', \
     f using ($1 == 0.8 ? $2 : 1/0):($5+1e-20) with linespoints lt 2 title 'e = 0.8', 1e-7 with lines lt 7 dt 2 title 'tolerance'
unset multiplot
