# V-COH-001: capillary force vs separation (exact), with the half-filling angle.
# The runner passes casedir, caseid and depth; the style sits two folders up from this script.
load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,500
set output casedir.'/'.caseid.'.png'
set border 11
set xlabel 'surface separation D [nm]'
set ylabel 'capillary force F_{coh} [nN]'
set y2label 'half-filling angle {/Symbol b} [rad]'
set y2tics
set yrange [0:*]
set key top right
set title cb_title('V-COH-001: capillary bridge between asperity tips (Eqs. 2-7, R = r_s)')
plot casedir.'/V-COH-001.csv' skip 1 using ($1*1e9):($2*1e9) with lines lt 1 lw 2 title 'force F(D), Eq. 2', \
     '' skip 1 using ($1*1e9):3 axes x1y2 with lines lt 2 dt 2 title 'half-filling angle {/Symbol b}(D)'
