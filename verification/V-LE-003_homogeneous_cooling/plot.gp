load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 800,500
set output casedir.'/'.caseid.'.png'
set xlabel 'time t [s]'
set ylabel 'granular temperature {/Symbol q} [m^2/s^2]'
set title cb_title("V-LE-003: homogeneous cooling of the DEM gas against Haff's law")
plot casedir.'/V-LE-003.csv' every ::1 using 1:2 with points pt 7 ps 0.5 lt 1 title 'DEM', \
     '' every ::1 using 1:3 with lines lw 2 lt 2 title "Haff's law (Lun 1984 cooling rate)"
