# V-EXT-003: Figure 3 (v_a,crit, v_b,crit, d_ij per pair with bootstrap CIs) of the steady-shear
# ensemble; the case writes figure3.gp (from extraction::figure3_gnuplot) beside its CSV.
cd casedir
load 'figure3.gp'
