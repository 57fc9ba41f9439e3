# `cohbench shear` contract: --json summary keys, output files, stats.json format keys, bad input,
# and --resume of a stopped run reproducing the uninterrupted one bit for bit.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "shear --help" -- "$CLI" shear --help
expect_grep "$TMP/out" "--resume" "help names --resume"
expect_rc 2 "shear without --out exits 2" -- "$CLI" shear --quick
expect_rc 2 "--rate without --duration exits 2" -- "$CLI" shear --quick --out "$TMP/x" --rate 75
expect_rc 2 "--cohesion maybe exits 2" -- "$CLI" shear --quick --out "$TMP/x" --cohesion maybe
expect_grep "$TMP/err" "cohesion" "message names --cohesion"
expect_rc 2 "--resume of an empty dir exits 2" -- "$CLI" shear --resume "$TMP/nothing"
# A full quick run.
expect_rc 0 "shear --quick --json" -- "$CLI" shear --quick --out "$TMP/a" --seed 7 --json
cp "$TMP/out" "$TMP/a.summary"
expect_json_keys "$TMP/a.summary" granular_temperature_m2_s2 particle_steps_per_second particles steps dt_s
checks=$((checks + 1))
if ! python3 - "$TMP/a.summary" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
g = d["granular_temperature_m2_s2"]
assert set(["mean", "stderr"]) <= set(g), g
assert g["mean"] > 0 and g["stderr"] >= 0, g
assert d["particles"] == 64 and d["steps"] > 0 and d["dt_s"] > 0
PY
then echo "FAIL: summary values"; fails=$((fails + 1)); fi
for f in stats.json timeseries.csv summary.json checkpoint.json; do
  checks=$((checks + 1)); [ -s "$TMP/a/$f" ] || { echo "FAIL: $f missing"; fails=$((fails + 1)); }
done
expect_json_keys "$TMP/a/stats.json" format commit date seed replicate scene particles box_length_m box_volume_m3 \
  particle_mass_kg particle_diameter_m sizes dt_s steps sample_interval_s intervals daughters \
  restructuring_breakages fraction_particles_above_S
expect_grep "$TMP/a/stats.json" '"format": "cohbench-shear-stats/1"' "stats format tag"
# Per-interval daughters and fraction above S: they add up to the whole-run figures.
checks=$((checks + 1))
if ! python3 - "$TMP/a/stats.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ivs = s["intervals"]
for k in ["breakages", "singlet_only", "fragments_above_S", "exchanges"]:
    assert sum(iv["daughters"][k] for iv in ivs) == s["daughters"][k], k
f = sum(iv["fraction_particles_above_S"] * iv["samples"] for iv in ivs) / sum(iv["samples"] for iv in ivs)
assert abs(f - s["fraction_particles_above_S"]) <= 1e-12 * max(1.0, f), (f, s["fraction_particles_above_S"])
PY
then echo "FAIL: per-interval daughters / fraction above S"; fails=$((fails + 1)); fi
expect_grep "$TMP/a/timeseries.csv" "t_s,shear_rate_1_s,theta_m2_s2,T_J" "time-series header"
# Stopped after the first checkpoint past 3000 steps, then resumed: identical to the uninterrupted run.
expect_rc 0 "stopped run" -- "$CLI" shear --quick --out "$TMP/b" --seed 7 --json --stop-after-steps 3000
expect_grep "$TMP/out" '"finished": false' "stopped run reports finished = false"
expect_rc 0 "resume" -- "$CLI" shear --resume "$TMP/b" --json
expect_grep "$TMP/out" '"resumed": true' "resumed run says so"
checks=$((checks + 1))
if ! python3 - "$TMP/a" "$TMP/b" <<'PY'
import json, sys
a = json.load(open(sys.argv[1] + "/checkpoint.json")); b = json.load(open(sys.argv[2] + "/checkpoint.json"))
for k in ["dem", "events", "statistics", "series_rows", "samples", "cumulative", "labels"]:
    assert a[k] == b[k], "checkpoint field %s differs" % k
sa = json.load(open(sys.argv[1] + "/stats.json")); sb = json.load(open(sys.argv[2] + "/stats.json"))
for k in ["intervals", "daughters", "steps", "restructuring_breakages", "fraction_particles_above_S"]:
    assert sa[k] == sb[k], "stats field %s differs" % k
PY
then echo "FAIL: resumed run differs from the uninterrupted one"; fails=$((fails + 1)); fi
# run_commits: one entry (this build) for a run made and resumed by the same build.
checks=$((checks + 1))
if ! python3 - "$TMP/a" "$TMP/b" <<'PY'
import json, sys
for d in sys.argv[1:]:
    s = json.load(open(d + "/stats.json")); c = json.load(open(d + "/checkpoint.json"))
    assert s["run_commits"] == [s["commit"]], (d, s["run_commits"], s["commit"])
    assert c["run_commits"] == s["run_commits"], (d, c["run_commits"])
PY
then echo "FAIL: run_commits of a one-build run"; fails=$((fails + 1)); fi
# Resuming a finished run reruns nothing and rewrites nothing (its provenance is kept).
cp -r "$TMP/a" "$TMP/a0"
expect_rc 0 "resume of a finished run" -- "$CLI" shear --resume "$TMP/a" --json
expect_grep "$TMP/out" '"already_finished": true' "resume of a finished run says so"
for f in stats.json summary.json checkpoint.json timeseries.csv; do
  checks=$((checks + 1))
  cmp -s "$TMP/a0/$f" "$TMP/a/$f" || { echo "FAIL: resume of a finished run rewrote $f"; fails=$((fails + 1)); }
done
# A checkpoint from before run_commits existed: the earlier builds are listed as unrecorded.
expect_rc 0 "stopped run (old checkpoint)" -- "$CLI" shear --quick --out "$TMP/c" --seed 7 --stop-after-steps 3000
python3 - "$TMP/c/checkpoint.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1])); del c["run_commits"]; json.dump(c, open(sys.argv[1], "w"))
PY
expect_rc 0 "resume of an old checkpoint" -- "$CLI" shear --resume "$TMP/c"
checks=$((checks + 1))
if ! python3 - "$TMP/c/stats.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["run_commits"] == ["unrecorded", s["commit"]], s["run_commits"]
PY
then echo "FAIL: run_commits of a resumed pre-run_commits checkpoint"; fails=$((fails + 1)); fi
finish
