# Figure 4 (Kellogg et al. 2023): DEM (points, 95 % intervals) and continuum (lines).
# Written by cohbench figure4; run `gnuplot figure4.gp` in this folder.
# cohbench's one figure style. Every figure script of the project loads it (verification/*/plot.gp,
# docs/figures, docs/results, the lab commands); the scripts that cohbench writes itself (figure3.gp,
# figure4.gp, figure4_continuum.gp, collide_sweep.gp, impact_speeds.gp) carry this same text,
# compiled in from this file at build time, so that they run anywhere without this checkout.
#
# What a script does after `load`:
#   set terminal @cb_term size W,H       (pngcairo, enhanced text, the common font and line width)
#   set logscale y; set format y cb_log  (log axes label their decades 10^n, never 0.00000001)
#   set title cb_title('what is shown')  (appends ", quick depth" etc. when the runner passed depth)
# Enhanced text: write subscripts with braces, D_{min}, v_{a,crit}; a bare "D_min" renders as D
# with subscript m followed by "in".

cb_term = "pngcairo enhanced font 'Sans,10' linewidth 1.3"
set terminal @cb_term size 800,500

# log-axis tick labels: powers of ten (put the ticks on decades: a log axis spanning less than a
# decade gets linear tick labels instead, set format y '%g')
cb_log = '10^{%L}'

# the verification runner passes depth ('quick', 'default' or 'full') beside casedir and caseid
if (!exists("depth")) depth = ""
cb_title(s) = (depth eq "" ? s : s.' ('.depth.' depth)')

set datafile separator ','
set datafile commentschars '#'
set encoding utf8

# colour-blind-safe line colours (Okabe and Ito), filled markers first, one marker per line type
set linetype 1 lc rgb '#0072B2' lw 1.5 pt 7 ps 1.1
set linetype 2 lc rgb '#D55E00' lw 1.5 pt 5 ps 1.0
set linetype 3 lc rgb '#009E73' lw 1.5 pt 9 ps 1.2
set linetype 4 lc rgb '#CC79A7' lw 1.5 pt 11 ps 1.2
set linetype 5 lc rgb '#E69F00' lw 1.5 pt 13 ps 1.2
set linetype 6 lc rgb '#56B4E9' lw 1.5 pt 6 ps 1.1
set linetype 7 lc rgb '#000000' lw 1.5 pt 4 ps 1.0
set linetype 8 lc rgb '#999999' lw 1.5 pt 8 ps 1.1
set linetype cycle 8

set grid back lc rgb '#e0e0e0' lw 1 dt 1
set key noopaque samplen 2.5 spacing 1.15
set tics out nomirror
set border 3 lw 1
set mxtics default
set mytics default
# a margin inside the frame so that no marker sits on it (autoscaled axes only)
set autoscale fix
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
set terminal @cb_term size 900,640
set key outside right
set xlabel 'total solids fraction {/Symbol e}_s'
S = 5
lo(x) = x > 0 ? x : 1e-30
# a lower bound of 0 (no agglomerate of that size in some replicate) runs off the bottom
set logscale y
set format y cb_log
set yrange [1e-8:*]
set output 'figure4a.png'
set title cb_title('Figure 4(a): fraction of particles in each size, DEM (points, 95 % CI) and continuum (lines)')
set ylabel 'number fraction {/Symbol f}_i'
plot for [k=1:S] 'figure4_dem.csv' using 1:(column(3*k-1)):(lo(column(3*k))):(column(3*k+1)) with yerrorbars lt k title sprintf('DEM, {/Symbol f}_%d', k), \
     for [k=1:S] 'figure4_continuum.csv' using 1:(column(1+k)) with lines lt k lw 2 title sprintf('continuum, {/Symbol f}_%d', k)
set output 'figure4b.png'
set title cb_title('Figure 4(b): entrainment flux, DEM (points, 95 % CI) and continuum (lines)')
set ylabel 'entrainment flux J [kg m^{-2} s^{-1}]'
plot for [k=1:S] 'figure4_dem.csv' using 1:(column(3*S+3*k-1)):(lo(column(3*S+3*k))):(column(3*S+3*k+1)) with yerrorbars lt k title sprintf('DEM, J_%d', k), \
     'figure4_dem.csv' using 1:(column(6*S+2)):(lo(column(6*S+3))):(column(6*S+4)) with yerrorbars lt 7 pt 4 ps 1.6 title 'DEM, J all sizes', \
     for [k=1:S] 'figure4_continuum.csv' using 1:(column(S+1+k)) with lines lt k lw 2 title sprintf('continuum, J_%d', k), \
     'figure4_continuum.csv' using 1:(column(2*S+2)) with lines lt 7 dt 2 lw 2 title 'continuum, J all sizes'
