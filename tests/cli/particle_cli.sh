#!/bin/sh
# CLI contracts of the particle room: JSON keys of eval capillary / eval hertz / collide, exit 2 on bad input.
# $1 = path of the cohbench CLI, $2 = source dir.
set -u
CLI="$1"
fail=0
has_keys() { # $1 = json text, rest = keys
  j="$1"; shift
  for k in "$@"; do
    echo "$j" | grep -q "\"$k\":" || { echo "missing key $k"; fail=1; }
  done
}
j=$("$CLI" eval capillary --D 2e-10 --json) || { echo "eval capillary failed"; fail=1; }
has_keys "$j" force_N beta_rad a1_m a2_m rupture_distance_m cohesive_energy_J
j=$("$CLI" eval capillary --D 1e-6 --json) || { echo "eval capillary past rupture failed"; fail=1; }
echo "$j" | grep -q '"force_N": 0.0' || { echo "force past rupture not 0"; fail=1; }
j=$("$CLI" eval hertz --overlap 5e-8 --rate 0.01 --json) || { echo "eval hertz failed"; fail=1; }
has_keys "$j" elastic_force_N damping_force_N E_eff_Pa R_eff_m m_eff_kg eta_kg_s
j=$("$CLI" collide --v 0.01 --json) || { echo "collide failed"; fail=1; }
has_keys "$j" restitution contact_time_s max_overlap_m stuck
j=$("$CLI" collide --v 0.0001 --json) || { echo "collide slow failed"; fail=1; }
echo "$j" | grep -q '"stuck": true' || { echo "slow impact not stuck"; fail=1; }
j=$("$CLI" collide --find-vcrit --vcrit-tol 1e-3 --json) || { echo "find-vcrit failed"; fail=1; }
has_keys "$j" critical_velocity_m_s
"$CLI" eval capillary --D 1e-10 --set cohesion.relative_humidity=0.995 >/dev/null 2>&1
[ $? -eq 2 ] || { echo "RH out of range did not exit 2"; fail=1; }
msg=$("$CLI" eval capillary --D 1e-10 --set cohesion.relative_humidity=0.995 2>&1)
echo "$msg" | grep -q "relative_humidity" || { echo "error does not name the key"; fail=1; }
"$CLI" collide --integrator rk4 >/dev/null 2>&1
[ $? -eq 2 ] || { echo "bad integrator did not exit 2"; fail=1; }
"$CLI" collide --v -1 >/dev/null 2>&1
[ $? -eq 2 ] || { echo "negative speed did not exit 2"; fail=1; }
exit $fail
