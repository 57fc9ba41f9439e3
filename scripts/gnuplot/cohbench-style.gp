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
