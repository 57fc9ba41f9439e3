# V-GAS-002: decay of a periodic shear wave, error of the decay rate against resolution.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,560
set output casedir.'/'.caseid.'.png'
# rows of the series interleave: grep picks one series, so that its line is not broken
sel(s) = '< grep -E "^'.s.'," "'.casedir.'/V-GAS-002.csv"'
set key top right
set logscale xy
set format x '%g'
set xtics (4, 8, 16, 32, 64, 128, 256)
set format y cb_log
set xlabel 'grid cells across one wavelength'
set ylabel 'decay-rate error |rate - {/Symbol n} k^2| / ({/Symbol n} k^2)'
set title cb_title('V-GAS-002: decay rate of a periodic shear wave against the exact {/Symbol n} k^2')
plot sel('u_x\(y\),1') using 3:8 with linespoints lt 1 title 'u_x(y), {/Symbol e}_g = 1', \
     sel('u_x\(y\),0.6') using 3:8 with points lt 2 pt 6 ps 2 title 'u_x(y), {/Symbol e}_g = 0.6', \
     sel('u_y\(z\),1') using 3:8 with linespoints lt 3 title 'u_y(z), {/Symbol e}_g = 1'
