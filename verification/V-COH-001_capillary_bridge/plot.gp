# V-COH-001: capillary force vs separation (exact), with the half-filling angle
set terminal pngcairo size 900,500
set output casedir.'/'.caseid.'.png'
set datafile separator ','
set xlabel 'surface separation D [nm]'
set ylabel 'F_{coh} [nN]'
set y2label 'beta [rad]'
set y2tics
set key top right
set title 'V-COH-001: capillary bridge at asperity tips (Eqs. 2-7, R = r_s)'
plot casedir.'/V-COH-001.csv' skip 1 using ($1*1e9):($2*1e9) with lines lw 2 title 'F(D), Eq. 2', \
     '' skip 1 using ($1*1e9):3 axes x1y2 with lines dt 2 title 'beta'
