# CLI contracts of eval drag/success/eeff/collision-frequency/ia with --json.
. "$(dirname "$0")/lib.sh"
# expect_json_value FILE PYEXPR DESCRIPTION : python expression over d (the JSON object) is true
expect_json_value() {
  checks=$((checks + 1))
  if ! python3 - "$1" "$2" <<'PY'
import json, sys, math
d = json.load(open(sys.argv[1]))
ok = eval(sys.argv[2])
sys.exit(0 if ok else 1)
PY
  then echo "FAIL: $3 ($2)"; head -c 400 "$1" | sed 's/^/  /'; fails=$((fails + 1)); fi
}
expect_rc 0 "eval --list names the kinetic models" -- "$CLI" eval --list
for m in drag success eeff collision-frequency ia; do expect_grep "$TMP/out" "$m" "eval --list has $m"; done

expect_rc 0 "eval drag --phi --re" -- "$CLI" eval drag --phi 0.2 --re 2 --json
expect_json_keys "$TMP/out" F F0 F1 F2 F3 w re_transition
expect_json_value "$TMP/out" "abs(d['F1'] - (0.11 + 0.00051*math.exp(11.6*0.2))) < 1e-14" "F1 dense branch"
expect_rc 0 "eval drag Stokes limit" -- "$CLI" eval drag --phi 0 --re 0 --json
expect_json_value "$TMP/out" "d['F'] == 1.0 and d['F0'] is None" "F = 1, F0 unused (null)"
expect_rc 0 "eval drag from slip uses the riser gas" -- "$CLI" eval drag --phi 0.0125 --eps-i 0.004 --d 64e-6 --slip 0.5 --json
expect_json_keys "$TMP/out" F F0 F1 F2 F3 w re_transition re K_volumetric
expect_json_value "$TMP/out" "abs(d['re'] - 0.97*(1-0.0125)*0.5*64e-6/(2*1.8335e-5)) < 1e-12" "Re radius-based, superficial"
expect_json_value "$TMP/out" "abs(d['K_volumetric'] - 18*1.8335e-5*(1-0.0125)**2*0.004*d['F']/64e-6**2) < 1e-9*d['K_volumetric']" "K_g,i corrected form"
expect_rc 0 "eval drag --set gas.density" -- "$CLI" eval drag --phi 0.0125 --eps-i 0.004 --d 64e-6 --slip 0.5 --set gas.density=1.94 --json
expect_json_value "$TMP/out" "abs(d['re'] - 1.94*(1-0.0125)*0.5*64e-6/(2*1.8335e-5)) < 1e-12" "scene override reaches Re"
expect_rc 2 "eval drag needs --phi" -- "$CLI" eval drag --re 1
expect_rc 2 "eval drag phi out of range" -- "$CLI" eval drag --phi 1.2 --re 1
expect_grep "$TMP/err" "phi" "message names phi"

expect_rc 0 "eval success" -- "$CLI" eval success --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --json
expect_json_keys "$TMP/out" sigma2 psi_a psi_b log_psi_b
expect_json_value "$TMP/out" "abs(d['sigma2'] - 2e-4) < 1e-18 and abs(d['psi_a'] + d['psi_b'] - 1) < 1e-15" "sigma2 and complement"
expect_rc 0 "eval success theta -> 1e-12" -- "$CLI" eval success --v-crit 0.05 --theta-i 1e-12 --theta-j 1e-12 --dof-i 3 --dof-j 3 --json
expect_json_value "$TMP/out" "d['psi_b'] == 0 and abs(d['log_psi_b'] + 0.0025/(2*2e-12)) < 1e-6*0.0025/(2*2e-12)" "log psi_b finite"
expect_rc 2 "eval success negative theta" -- "$CLI" eval success --v-crit 0.05 --theta-i -1 --theta-j 1e-4

expect_rc 0 "eval eeff" -- "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 0.9 --json
expect_json_keys "$TMP/out" e_eff_mean z
expect_json_value "$TMP/out" "abs(d['z'] - 0.5) < 1e-15 and abs(d['e_eff_mean'] - d['e_eff_mean_quadrature']) < 1e-11" "closed form = quadrature"
expect_rc 0 "eval eeff e_int = 1" -- "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 1 --json
expect_rc 2 "eval eeff singlet reading needs --v-crit-11" -- "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 0.9 --set closures.eeff_lower_limit=singlet
expect_rc 0 "eval eeff singlet reading" -- "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 0.9 --set closures.eeff_lower_limit=singlet --v-crit-11 0.01 --json
expect_json_value "$TMP/out" "d['lower_limit'] == 'singlet' and d['e_eff_mean'] < 0.9" "singlet reading applied"

expect_rc 0 "eval collision-frequency" -- "$CLI" eval collision-frequency --n-i 1e12 --n-j 1e12 --d-ij 64e-6 --g0 1.2 --theta-i 1e-4 --theta-j 1e-4 --json
expect_json_keys "$TMP/out" omega
expect_json_value "$TMP/out" "abs(d['omega'] - 1e24*64e-6**2*1.2*math.sqrt(8*math.pi*2e-4)) < 1e-12*d['omega']" "Eq. 17 with sqrt"
expect_rc 0 "eval collision-frequency like pair" -- "$CLI" eval collision-frequency --n-i 1e12 --n-j 1e12 --d-ij 64e-6 --g0 1.2 --theta-i 1e-4 --theta-j 1e-4 --like-pair --json
expect_json_value "$TMP/out" "abs(d['omega'] - 0.5e24*64e-6**2*1.2*math.sqrt(8*math.pi*2e-4)) < 1e-12*d['omega']" "like pair counted once"

expect_rc 0 "eval ia" -- "$CLI" eval ia --d 64e-6,80.6e-6 --rho 2500,2500 --eps 0.005,0.005 --T 3.4e-14,6.9e-14 --e-int 0.9 --json
expect_json_keys "$TMP/out" g0 drag_coefficient N
expect_json_value "$TMP/out" "len(d['g0']) == 2 and abs(d['drag_coefficient'][0][1] - d['drag_coefficient'][1][0]) < 1e-12*d['drag_coefficient'][0][1]" "2x2 symmetric C"
expect_rc 0 "eval ia e = 1 conserves" -- "$CLI" eval ia --d 64e-6,80.6e-6 --rho 2500,2500 --eps 0.005,0.005 --T 3.4e-14,6.9e-14 --e-int 1 --json
expect_json_value "$TMP/out" "abs(d['N'][0][1] + d['N'][1][0]) < 1e-12*abs(d['N'][0][1])" "N_ij + N_ji = 0"
expect_rc 2 "eval ia list lengths" -- "$CLI" eval ia --d 64e-6 --rho 2500,2500 --eps 0.005 --T 1e-14 --e-int 0.9
expect_rc 2 "eval ia zero T" -- "$CLI" eval ia --d 64e-6 --rho 2500 --eps 0.005 --T 0 --e-int 0.9
expect_rc 0 "eval ia exact series" -- "$CLI" eval ia --d 64e-6,101.6e-6 --rho 2500,2500 --eps 0.005,0.005 --T 3.4e-14,1.7e-13 --e-int 0.9 --r-series exact --json
expect_json_value "$TMP/out" "d['r_series'] == 'exact'" "series mode echoed"
expect_rc 2 "eval ia bad series" -- "$CLI" eval ia --d 64e-6 --rho 2500 --eps 0.005 --T 1e-14 --e-int 0.9 --r-series full
expect_grep "$TMP/err" "r-series" "message names --r-series"
finish
