load ARG0[:strlen(ARG0)-7].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 900,500
set output casedir.'/'.caseid.'.png'
set multiplot layout 1,2 title cb_title('V-LE-002: elastic gas, energy conservation and collisions')
set xlabel 'time t [s]'
set xtics rotate by 30 right
set ylabel 'kinetic energy E(t)/E(0)'
plot casedir.'/V-LE-002.csv' every ::1 using 1:3 with lines lt 1 title 'E(t)/E(0)'
set ylabel 'cumulative contact onsets'
plot casedir.'/V-LE-002.csv' every ::1 using 1:4 with lines lt 2 title 'contact onsets'
unset multiplot
