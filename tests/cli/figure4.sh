# CLI contract of `cohbench figure4`: the --json keys, the files, the bookkeeping of
# the pipeline, reuse of finished runs, the continuum side equal to `riser-continuum`, and bad input
# (exit 2, nothing written, nothing already written lost).
. "$(dirname "$0")/lib.sh"
# a tiny box (8 x 16 x 8 cells) for 10 ms at two eps_s: seconds, not a steady state
TINY="--set riser.width=0.001024 --set riser.height=0.002048 --set riser.duration=0.01 --set riser.averaging_start=0.005 --set riser.output_interval=5e-4 --set riser.checkpoint_interval=0.005"
expect_rc 0 "help" -- "$CLI" figure4 --help
for o in --out --quick --full --inputs --json --replicates --jobs --eps-s --input-samples --no-plots --collisions; do
  expect_option "$TMP/out" "$o" "help names $o"
done
# shellcheck disable=SC2086
expect_rc 0 "tiny run" -- "$CLI" figure4 --quick --out "$TMP/a" --eps-s 0.0075 0.02 --jobs 2 $TINY --input-samples 20 --json
cp "$TMP/out" "$TMP/a.json"
for f in figure4_dem.csv figure4_continuum.csv figure4_errors.csv figure4_choices.csv figure4_inputs_band.csv \
  figure4.json figure4.gp dem/eps_0.0075/r0/summary.json dem/eps_0.02/r0/checkpoint.json; do
  checks=$((checks + 1)); [ -s "$TMP/a/$f" ] || { echo "FAIL: $f not written"; fails=$((fails + 1)); }
done
if command -v gnuplot >/dev/null 2>&1; then
  for f in figure4a.png figure4b.png; do
    checks=$((checks + 1)); [ -s "$TMP/a/$f" ] || { echo "FAIL: $f not drawn"; fails=$((fails + 1)); }
  done
fi
# every key of the --json list, the bookkeeping, and the default inputs (the shipped table)
python3 - "$TMP/a.json" <<'PY' || { echo "FAIL: keys or bookkeeping of the tiny run"; fails=$((fails + 1)); }
import json, math, sys
d = json.load(open(sys.argv[1]))
for k in ["results", "max_total_rel_error", "worst_phi_ratio"]:
    assert k in d, k
assert d["inputs"].endswith("reference-data/full-ensemble-continuum-inputs.csv"), d["inputs"]
assert [r["eps_s"] for r in d["results"]] == [0.0075, 0.02]
S = d["sizes"]
for r in d["results"]:
    for k in ["eps_s", "dem", "continuum", "total_entrainment_rel_error", "phi_ratio"]:
        assert k in r, k
    dem, c = r["dem"], r["continuum"]
    for k in ["phi", "phi_ci", "entrainment_kg_m2_s", "total_entrainment_kg_m2_s", "total_ci"]:
        assert k in dem, k
    for k in ["phi", "entrainment_kg_m2_s", "total_entrainment_kg_m2_s"]:
        assert k in c, k
    assert len(dem["phi"]) == S and len(dem["phi_ci"]) == S and len(r["phi_ratio"]) == S
    lo, hi = dem["total_ci"]
    assert lo <= dem["total_entrainment_kg_m2_s"] <= hi
    # the same particles in phi and J; the frame shift of the gas applied to every size
    b = dem["bookkeeping"]
    assert b["max_particle_count_error"] < 1e-12, b
    assert b["max_flux_count_error"] < 1e-9, b
    assert b["max_flux_definition_error"] < 1e-12, b
    assert b["max_frame_error"] < 1e-12, b
    assert abs(sum(dem["phi"]) + dem["fraction_above_S"] - 1) < 1e-12
    # continuum: mass balance and the same frame
    assert abs(sum(c["phi"]) - 1) < 1e-9 and c["mass_conservation_error"] < 1e-9, c
    assert abs(c["u_gas_m_s"] - d["target_gas_velocity_m_s"]) < 1e-12
    err = c["total_entrainment_kg_m2_s"] / dem["total_entrainment_kg_m2_s"] - 1
    assert abs(err - r["total_entrainment_rel_error"]) < 1e-12
assert abs(d["max_total_rel_error"] - max(abs(r["total_entrainment_rel_error"]) for r in d["results"])) < 1e-15
assert len(d["choices"]) >= 8 and all(len(ch["results"]) == 2 for ch in d["choices"])
split = [ch for ch in d["choices"] if ch["assignment"] == "continuum.generation_split=equal"][0]
assert all(x["failure"] == "" and x["total_entrainment_kg_m2_s"] > 0 for x in split["results"]), split
assert d["inputs_band"]["samples"] > 0 and len(d["inputs_band"]["results"]) == 2
PY
checks=$((checks + 1))
# the continuum side is `riser-continuum` at the same eps_s with the same table
expect_rc 0 "riser-continuum at 0.02" -- "$CLI" riser-continuum --inputs "$SRC/reference-data/full-ensemble-continuum-inputs.csv" --eps-s 0.02 --json
python3 - "$TMP/a.json" "$TMP/out" <<'PY' || { echo "FAIL: figure4's continuum differs from riser-continuum"; fails=$((fails + 1)); }
import json, sys
f4 = json.load(open(sys.argv[1]))["results"][1]["continuum"]
rc = json.load(open(sys.argv[2]))
assert f4["phi"] == rc["phi"], (f4["phi"], rc["phi"])
assert f4["total_entrainment_kg_m2_s"] == rc["total_entrainment_kg_m2_s"]
PY
checks=$((checks + 1))
# rerun: the finished runs are reused (same DEM table rows)
sed '/^#/d' "$TMP/a/figure4_dem.csv" | cut -d, -f1-40 > "$TMP/dem1"
# shellcheck disable=SC2086
expect_rc 0 "rerun reuses" -- "$CLI" figure4 --quick --out "$TMP/a" --eps-s 0.0075 0.02 $TINY --input-samples 0 --no-plots
sed '/^#/d' "$TMP/a/figure4_dem.csv" | cut -d, -f1-40 > "$TMP/dem2"
checks=$((checks + 1)); cmp -s "$TMP/dem1" "$TMP/dem2" || { echo "FAIL: rerun changed the DEM table"; fails=$((fails + 1)); }
# --collisions: the runs track their collisions (riser.collision_tracking) without changing them
# shellcheck disable=SC2086
expect_rc 0 "collisions run" -- "$CLI" figure4 --quick --collisions --out "$TMP/c" --eps-s 0.02 $TINY --input-samples 0 --no-plots --json
cp "$TMP/out" "$TMP/c.json"
checks=$((checks + 1)); [ -s "$TMP/c/figure4_collisions.csv" ] || { echo "FAIL: figure4_collisions.csv not written"; fails=$((fails + 1)); }
sed '/^#/d' "$TMP/a/figure4_dem.csv" | sed -n 3p | cut -d, -f1-48 > "$TMP/plain"
sed '/^#/d' "$TMP/c/figure4_dem.csv" | sed -n 2p | cut -d, -f1-48 > "$TMP/tracked"
checks=$((checks + 1)); cmp -s "$TMP/plain" "$TMP/tracked" || { echo "FAIL: collision tracking changed the DEM results"; fails=$((fails + 1)); }
python3 - "$TMP/c.json" "$TMP/c/dem/eps_0.02/r0/summary.json" <<'PY' || { echo "FAIL: collision keys"; fails=$((fails + 1)); }
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
c = r["collisions"]
for k in ["pairs", "breakages", "singlet_only_breakage_fraction", "fragment_size_counts", "collisions_above_S"]:
    assert k in c, k
s = json.load(open(sys.argv[2]))["collisions"]
run = s["run"]
assert run["collisions_started"] == run["collisions_decided"] + s["pending_at_end"], run
assert run["bond_onsets_between_bodies"] >= run["collisions_started"], run
assert s["sample_interval_s"] <= 0.1 * s["contact_time_s"] * (1 + 1e-12), s
assert len(c["pairs"]) == len([p for p in s["pairs"] if p["j"] <= 5 and p["collisions"] > 0])
for p in c["pairs"]:
    for k in ["psi_a", "psi_a_ci", "psi_a_eq18_dem_theta", "psi_b", "impact_mean_m_s", "rate_per_m3_s", "rate_eq17_dem_theta_per_m3_s"]:
        assert k in p, k
    lo, hi = p["psi_a_ci"]
    assert lo <= p["psi_a"] <= hi, p
PY
checks=$((checks + 1))
# bad input: exit 2, the message names the option, its value and the range; nothing written
bad() {
  local what=$1 msg=$2; shift 3
  expect_rc 2 "$what" -- "$@" && expect_fgrep "$TMP/err" "$msg" "$what: message"
  expect_absent "$TMP/none" "$what: nothing written"
}
bad "--replicates 0" "--replicates = 0: must be in [1, 1000]" -- "$CLI" figure4 --out "$TMP/none" --replicates 0
bad "--eps-s 0.7" "--eps-s = 0.7: must be in (0, 0.64)" -- "$CLI" figure4 --out "$TMP/none" --eps-s 0.7
bad "--input-samples -1" "--input-samples = -1: must be in [0, 1e+05]" -- "$CLI" figure4 --out "$TMP/none" --input-samples -1
bad "--eps-s twice" "--eps-s = 0.01: given twice" -- "$CLI" figure4 --out "$TMP/none" --eps-s 0.01 0.02 0.01
bad "--jobs -1" "--jobs = -1: must be in [0, 4096]" -- "$CLI" figure4 --out "$TMP/none" --jobs -1
bad "missing inputs" "$TMP/missing.csv" -- "$CLI" figure4 --quick --out "$TMP/none" --inputs "$TMP/missing.csv"
bad "quick and full" "at most one of --quick and --full" -- "$CLI" figure4 --quick --full --out "$TMP/none"
expect_rc 2 "no --out" -- "$CLI" figure4 --quick
expect_fgrep "$TMP/err" "figure4 needs --out DIR" "no --out: message"
# a folder holding runs of another seed is refused before any work, and nothing in it is touched
sum_before=$(find "$TMP/a" -type f -exec md5sum {} + | sort | md5sum)
# shellcheck disable=SC2086
expect_rc 2 "other seed" -- "$CLI" figure4 --quick --out "$TMP/a" --eps-s 0.0075 0.02 $TINY --seed 7
expect_fgrep "$TMP/err" "holds a riser-dem run of another scene, seed or replicate" "other seed: message"
sum_after=$(find "$TMP/a" -type f -exec md5sum {} + | sort | md5sum)
checks=$((checks + 1)); [ "$sum_before" = "$sum_after" ] || { echo "FAIL: a refused run changed DIR"; fails=$((fails + 1)); }
finish
