#!/usr/bin/env bash
# CLI contract of `cohbench riser-continuum`: JSON keys, exit codes. Args: CLI SOURCE_DIR
set -u
cli="$1"; src="$2"; fail=0
inputs="$src/reference-data/sample-continuum-inputs.csv"
out=$("$cli" riser-continuum --inputs "$inputs" --eps-s 0.0125 --json) || { echo "run failed"; exit 1; }
for k in eps_s phi entrainment_kg_m2_s total_entrainment_kg_m2_s theta_m2_s2 u_m_s u_gas_m_s steady_residual \
         mass_conservation_error time_to_steady_s; do
  echo "$out" | python3 -c "import json,sys; d=json.load(sys.stdin); assert '$k' in d, '$k'" || { echo "missing key $k"; fail=1; }
done
echo "$out" | python3 -c "
import json,sys; d=json.load(sys.stdin)
assert len(d['phi']) == 5 and abs(sum(d['phi']) - 1) < 1e-12, d['phi']
assert abs(d['u_gas_m_s'] - 0.515) < 1e-12
assert abs(sum(d['entrainment_kg_m2_s']) - d['total_entrainment_kg_m2_s']) < 1e-9
assert d['steady_residual'] < 1e-6 and d['mass_conservation_error'] < 1e-10
" || { echo "contract values wrong"; fail=1; }
# --solver: the default auto path is the direct solve; transient and the
# direct solve agree to 10x the transient's residual; --cross-check reports the same root.
echo "$out" | python3 -c "
import json,sys; d=json.load(sys.stdin)
assert d['solver'] == 'auto' and d['solver_used'] == 'steady', (d['solver'], d['solver_used'])
assert d['newton_iterations'] > 0 and d['time_to_steady_s'] is None and d['max_growth_rate_1_s'] < 0
assert d['steady_residual'] < 1e-10
" || { echo "direct-solve keys wrong"; fail=1; }
outt=$("$cli" riser-continuum --inputs "$inputs" --eps-s 0.0125 --solver transient --json) || { echo "transient run failed"; fail=1; }
python3 -c "
import json,sys; a=json.loads(sys.argv[1]); t=json.loads(sys.argv[2])
assert t['solver_used'] == 'transient' and t['time_to_steady_s'] > 0 and t['newton_iterations'] == 0
r = t['steady_residual']
for x, y in zip(a['phi'], t['phi']): assert abs(x - y) <= 10 * r * y, (x, y, r)
" "$out" "$outt" || { echo "steady and transient disagree"; fail=1; }
outc=$("$cli" riser-continuum --inputs "$inputs" --eps-s 0.0125 --cross-check --json) || { echo "cross-check run failed"; fail=1; }
echo "$outc" | python3 -c "
import json,sys; d=json.load(sys.stdin); c=d['cross_check']
assert c['same_root'] is True and c['max_rel_diff_phi'] <= 2 * c['predicted_rel_diff_phi'] + 1e-9, c
" || { echo "cross-check keys wrong"; fail=1; }
err=$("$cli" riser-continuum --inputs "$inputs" --eps-s 0.0125 --solver newton 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || { echo "--solver newton must exit 2 (got $rc)"; fail=1; }
echo "$err" | grep -q -- "--solver = 'newton'" || { echo "bad --solver message does not name the option: $err"; fail=1; }
# refused DESCRIPTION TEXT ARGS... : riser-continuum ARGS --out DIR exits 2, its stderr holds TEXT
# (a fixed string naming the option or file), and DIR is not created.
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
refused() {
  local what=$1 text=$2; shift 2
  local err rc
  err=$("$cli" riser-continuum "$@" --out "$tmp/none" 2>&1 >/dev/null); rc=$?
  [ $rc -eq 2 ] || { echo "$what must exit 2 (got $rc): $err"; fail=1; }
  printf '%s' "$err" | grep -q -F -- "$text" || { echo "$what: message lacks '$text': $err"; fail=1; }
  [ ! -e "$tmp/none" ] || { echo "$what: wrote $tmp/none"; fail=1; rm -rf "$tmp/none"; }
}
refused "eps 0.9" "--eps-s = 0.9: must be in (0, 0.64)" --inputs "$inputs" --eps-s 0.9
refused "both modes" "riser-continuum needs exactly one of --eps-s X or --sweep" --inputs "$inputs" --eps-s 0.01 --sweep
refused "bad file" "/nonexistent.csv" --inputs /nonexistent.csv --eps-s 0.01
# The shipped full-ensemble table (censored cells, infinite bounds) carries its ensemble provenance
# and drives the riser to a conserving steady state.
full="$src/reference-data/full-ensemble-continuum-inputs.csv"
{ grep -q '^# ensemble: ' "$full" && grep -q '^# replicate_commits: ' "$full"; } || { echo "full-ensemble table lacks its provenance"; fail=1; }
outf=$("$cli" riser-continuum --inputs "$full" --eps-s 0.0125 --json 2>/dev/null) || { echo "full-ensemble table not readable"; fail=1; }
echo "$outf" | python3 -c "
import json,sys; d=json.load(sys.stdin)
assert len(d['phi']) == 5 and abs(sum(d['phi']) - 1) < 1e-12, d['phi']
assert d['steady_residual'] < 1e-6 and d['mass_conservation_error'] < 1e-10
" || { echo "full-ensemble riser values wrong"; fail=1; }
# Without --inputs the command reads the shipped ensemble table, says so (JSON "inputs",
# "inputs_default"; the text's first line) and gives the same state as --inputs with that table.
outd=$("$cli" riser-continuum --eps-s 0.0125 --json 2>/dev/null) || { echo "run without --inputs failed"; fail=1; }
python3 -c "
import json,sys; d=json.loads(sys.argv[1]); f=json.loads(sys.argv[2])
assert d['inputs'].endswith('reference-data/full-ensemble-continuum-inputs.csv'), d['inputs']
assert d['inputs_default'] is True and f['inputs_default'] is False
assert d['phi'] == f['phi'] and d['total_entrainment_kg_m2_s'] == f['total_entrainment_kg_m2_s']
" "$outd" "$outf" || { echo "the default inputs are not the shipped ensemble table"; fail=1; }
"$cli" riser-continuum --eps-s 0.0125 2>/dev/null | head -1 | grep -q "full-ensemble-continuum-inputs.csv (default" \
  || { echo "the text output does not name the default table"; fail=1; }
# --out with one point writes the figure without gnuplot warnings (an x range of its own).
od=$(mktemp -d); trap 'rm -rf "$od"' EXIT
"$cli" riser-continuum --inputs "$inputs" --eps-s 0.0125 --out "$od" >/dev/null 2>"$od/err" || { echo "--out run failed"; fail=1; }
[ -s "$od/riser_continuum_sweep.csv" ] || { echo "--out wrote no sweep table"; fail=1; }
if grep -qi "warning" "$od/err"; then echo "--out printed warnings:"; cat "$od/err"; fail=1; fi
exit $fail
