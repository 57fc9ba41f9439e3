# Figure 2 of Kellogg et al. (2023) at paper scale, from one `cohbench shear` run folder:
# (a) the shear rate and (b) the granular temperature against time, plus (c) the agglomerate
# state (fraction of particles in singlets and the largest agglomerate).
# Usage: gnuplot -e "run='runs/r0'; out='docs/figures/figure2_paper_scale.png'" docs/figures/figure2.gp
if (!exists("run")) run = 'runs/r0'
if (!exists("out")) out = 'figure2.png'
f = run.'/timeseries.csv'
load ARG0[:strlen(ARG0)-strlen('figure2.gp')].'../../scripts/gnuplot/cohbench-style.gp'
set terminal @cb_term size 1000,900
set output out
set multiplot layout 3,1 title 'Figure 2: oscillating shear flow, 471 cohesive particles (Table 1), '.run noenhanced
set lmargin 12
unset xlabel
set ylabel 'shear rate d{/Symbol g}/dt [1/s]'
set yrange [0:250]
plot f using 't_s':'shear_rate_1_s' with steps lt 1 lw 2 title '(a) imposed shear rate'
set ylabel 'granular temperature {/Symbol q} [m^2/s^2]'
set logscale y
set key bottom right
set format y cb_log
set autoscale y
plot f using 't_s':'theta_imposed_m2_s2' with lines lt 1 lw 1 title '(b) {/Symbol q} = ⟨C^2⟩/3 about the imposed profile', \
     f using 't_s':'theta_m2_s2' with lines lt 2 lw 1 title '{/Symbol q} about the measured profile'
unset logscale y
set key bottom right
set format y '%g'
set ylabel 'number of particles'
set xlabel 'time t [s]'
set yrange [0:480]
set key center right
plot f using 't_s':'n_1' with lines lt 1 title '(c) particles in singlets (n_1)', \
     f using 't_s':'largest_size' with lines lt 2 title 'particles in the largest agglomerate'
unset multiplot
