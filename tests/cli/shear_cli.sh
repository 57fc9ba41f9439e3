# `cohbench shear` contract: --json summary keys, output files, stats.json format keys, bad input,
# and --resume of a stopped run reproducing the uninterrupted one bit for bit.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "shear --help" -- "$CLI" shear --help
expect_grep "$TMP/out" "--resume" "help names --resume"
expect_rc 2 "shear without --out exits 2" -- "$CLI" shear --quick
expect_fgrep "$TMP/err" "shear needs --out DIR" "message names --out"
expect_rc 2 "--rate without --duration exits 2" -- "$CLI" shear --quick --out "$TMP/x" --rate 75
expect_fgrep "$TMP/err" "--rate and --duration go together" "message names --rate and --duration"
expect_absent "$TMP/x" "--rate without --duration writes nothing"
expect_rc 2 "--cohesion maybe exits 2" -- "$CLI" shear --quick --out "$TMP/x" --cohesion maybe
expect_fgrep "$TMP/err" "--cohesion = maybe: must be on or off" "message names --cohesion, its value and the choices"
expect_absent "$TMP/x" "--cohesion maybe writes nothing"
expect_rc 2 "--resume of an empty dir exits 2" -- "$CLI" shear --resume "$TMP/nothing"
expect_fgrep "$TMP/err" "--resume $TMP/nothing: no checkpoint.json there" "message names --resume and the missing checkpoint"
expect_absent "$TMP/nothing" "--resume of nothing creates nothing"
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
w = [iv["temperature_samples"] for iv in ivs]  # the averages' samples (exposure counts every one)
f = sum(iv["fraction_particles_above_S"] * k for iv, k in zip(ivs, w)) / sum(w)
assert abs(f - s["fraction_particles_above_S"]) <= 1e-12 * max(1.0, f), (f, s["fraction_particles_above_S"])
PY
then echo "FAIL: per-interval daughters / fraction above S"; fails=$((fails + 1)); fi
expect_grep "$TMP/a/timeseries.csv" "t_s,shear_rate_1_s,theta_m2_s2,T_J" "time-series header"
# Every onset between distinct bodies is accounted for; the paper's temperature frame;
# the singlet-singlet impact-speed histogram.
checks=$((checks + 1))
if ! python3 - "$TMP/a/stats.json" "$TMP/a.summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); m = json.load(open(sys.argv[2]))
a = s["collision_accounting"]
assert a["balanced"] is True, a
assert a["collisions_started"] == a["collisions_in_table"] + a["collisions_above_S"] + a["collisions_pending_at_end"], a
assert a["decided_settled"] + a["decided_next_collision"] + a["decided_max_duration"] == a["collisions_in_table"] + a["collisions_above_S"], a
assert a["bond_onsets_between_bodies"] >= a["collisions_started"] > 0, a
assert sum(p["collisions"] for iv in s["intervals"] for p in iv["pairs"]) == a["collisions_in_table"] == s["collisions_total"]
assert s["temperature_frame"] == "measured_profile" and s["collision_definition"] == "every-onset"
for iv in s["intervals"]:
    assert iv["theta_imposed_particle_m2_s2"] >= iv["theta_particle_m2_s2"] * 0.999, iv  # the fit removes more
    h = iv["impact_speed_11"]
    assert h["bin_width_m_s"] > 0 and len(h["counts"]) > 0
assert sum(sum(iv["impact_speed_11"]["counts"]) + iv["impact_speed_11"]["above_range"] + iv["impact_speed_11"]["receding"]
           for iv in s["intervals"]) > 0
assert m["collision_accounting"]["balanced"] is True and 0 < m["counted_fraction"] <= 1
PY
then echo "FAIL: collision accounting / temperature frame / impact speeds"; fails=$((fails + 1)); fi
expect_grep "$TMP/a/timeseries.csv" "theta_imposed_m2_s2,drift_x_m_s" "time-series imposed-frame columns"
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
# Snapshots in both formats: extended XYZ and VTK PolyData with a ParaView collection.
expect_rc 0 "snapshots xyz+vtp" -- "$CLI" shear --quick --out "$TMP/s" --seed 7 --snapshots 0.002 --set shear.snapshot_format=both
checks=$((checks + 1))
if ! python3 - "$TMP/s" <<'PY'
import glob, os, sys, xml.etree.ElementTree as ET
d = sys.argv[1] + "/snapshots"
xyz = sorted(glob.glob(d + "/snap_*.xyz")); vtp = sorted(glob.glob(d + "/snap_*.vtp"))
assert len(xyz) >= 2 and [os.path.splitext(f)[0] for f in xyz] == [os.path.splitext(f)[0] for f in vtp], (xyz, vtp)
coll = ET.parse(d + "/snapshots.pvd").getroot().find("Collection")
sets = coll.findall("DataSet")
assert [s.get("file") for s in sets] == [os.path.basename(f) for f in vtp]
times = [float(s.get("timestep")) for s in sets]
assert times == sorted(times) and len(set(times)) == len(times), times
for f, t in zip(vtp, times):
    root = ET.parse(f).getroot()
    piece = root.find("PolyData/Piece")
    n = int(piece.get("NumberOfPoints"))
    assert n == 64 == int(open(f.replace(".vtp", ".xyz")).readline())
    arrays = {a.get("Name"): a.text.split() for a in root.iter("DataArray")}
    assert len(arrays["position_m"]) == 3 * n and len(arrays["velocity_m_s"]) == 3 * n
    assert len(arrays["radius_m"]) == n and len(arrays["agglomerate_size"]) == n and len(arrays["offsets"]) == n
    assert abs(float(arrays["TIME"][0]) - t) <= 1e-9 * max(t, 1e-300) + 1e-15, (arrays["TIME"], t)
    # the same particles as the XYZ snapshot
    x = open(f.replace(".vtp", ".xyz")).read().splitlines()[2].split()
    assert abs(float(x[1]) - float(arrays["position_m"][0])) <= 1e-12 * abs(float(x[1]))
PY
then echo "FAIL: vtp/pvd snapshots"; fails=$((fails + 1)); fi
expect_rc 2 "bad snapshot format exits 2" -- "$CLI" shear --quick --out "$TMP/s2" --set shear.snapshot_format=vtk
expect_grep "$TMP/err" "shear.snapshot_format" "message names the key"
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
