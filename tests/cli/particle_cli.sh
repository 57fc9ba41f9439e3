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
# refused DESCRIPTION TEXT OUTDIR command... : exit 2, stderr holds TEXT (a fixed string naming the
# key or option, its value and range), nothing on stdout, and OUTDIR ("-" for a command without
# --out) not created.
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
refused() {
  what=$1; text=$2; dir=$3; shift 3
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"; rc=$?
  [ $rc -eq 2 ] || { echo "$what did not exit 2 (got $rc)"; fail=1; }
  grep -q -F -- "$text" "$tmp/stderr" || { echo "$what: message lacks '$text':"; cat "$tmp/stderr"; fail=1; }
  [ ! -s "$tmp/stdout" ] || { echo "$what: printed a result"; fail=1; }
  if [ "$dir" != "-" ] && [ -e "$dir" ]; then echo "$what: wrote $dir"; fail=1; rm -rf "$dir"; fi
}
refused "RH out of range" "cohesion.relative_humidity = 0.995 (from --set): must be in [1e-06, 0.99]" - \
  "$CLI" eval capillary --D 1e-10 --set cohesion.relative_humidity=0.995
refused "bad integrator" "--integrator = rk4" "$tmp/none" "$CLI" collide --integrator rk4 --out "$tmp/none"
refused "negative speed" "--v = -1: must be in (0, inf) m/s" "$tmp/none" "$CLI" collide --v -1 --out "$tmp/none"
exit $fail
