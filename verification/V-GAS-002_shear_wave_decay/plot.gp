# V-GAS-002: decay of a periodic shear wave
set terminal pngcairo size 800,560 enhanced font 'Sans,10'
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set datafile commentschars '#'
set key top right
set logscale xy
set xlabel 'cells across the wave'
set ylabel '|rate - nu k^2| / (nu k^2)'
plot '< grep -E "^u_x\(y\),1," V-GAS-002.csv' using 3:8 with linespoints title 'u_x(y), eps_g = 1', \
     '< grep -E "^u_x\(y\),0.6," V-GAS-002.csv' using 3:8 with points pt 6 ps 2 title 'u_x(y), eps_g = 0.6', \
     '< grep -E "^u_y\(z\),1," V-GAS-002.csv' using 3:8 with linespoints title 'u_y(z), eps_g = 1'
