# V-CON-002: restitution vs impact speed for several e_int, clipped and tensile damping force
set terminal pngcairo size 900,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set logscale x
set xlabel 'impact speed v [m/s]'
set ylabel 'restitution e = v_{out}/v'
set key outside right
set title 'V-CON-002: delta^{1/4} damping, e independent of v'
plot casedir.'/V-CON-002.csv' skip 1 using 2:3 with points pt 7 title 'clipped', \
     '' skip 1 using 2:4 with points pt 6 title 'tensile (literal Table 2)', \
     '' skip 1 using 2:1 with lines dt 2 title 'e_{int}'
