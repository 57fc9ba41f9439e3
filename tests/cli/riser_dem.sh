# CLI contract of `cohbench riser-dem`: the --json keys, bad input (exit 2, nothing
# written), and --resume of a stopped run reproducing the uninterrupted one bit for bit.
. "$(dirname "$0")/lib.sh"
TINY="--set riser.width=0.001024 --set riser.height=0.002048 --set riser.output_interval=2e-4 --set riser.checkpoint_interval=1e-3"
expect_rc 0 "help" -- "$CLI" riser-dem --help
for o in --eps-s --out --duration --particles --replicate --seed --cohesion --threads --quick --json --resume --snapshots; do
  expect_option "$TMP/out" "$o" "help names $o"
done
# every key of the --json list (docs/theory-riser-dem.md)
# shellcheck disable=SC2086
expect_rc 0 "tiny run" -- "$CLI" riser-dem --eps-s 0.01 --out "$TMP/a" --duration 0.004 $TINY --json
expect_json_keys "$TMP/out" eps_s particles gas_cells simulated_time_s averaging_window_s phi fraction_above_S \
  entrainment_kg_m2_s total_entrainment_kg_m2_s slip_velocity_m_s theta_m2_s2 u_gas_m_s steady steady_criterion \
  momentum_balance_error gas_mass_error particle_steps_per_second phi_stderr entrainment_stderr_kg_m2_s \
  total_entrainment_stderr_kg_m2_s gas_dt_mean_s gas_drag_courant_max intervals_per_gas_step coupling_interval_mean_s gas_scheme
for f in timeseries.csv stats.json summary.json checkpoint.json; do
  checks=$((checks + 1)); [ -s "$TMP/a/$f" ] || { echo "FAIL: $f not written"; fails=$((fails + 1)); }
done
python3 - "$TMP/out" <<'PY' || { echo "FAIL: bookkeeping of the tiny run"; fails=$((fails + 1)); }
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(sum(d["phi"]) + d["fraction_above_S"] - 1) < 1e-12, d["phi"]
assert d["momentum_balance_error"] < 1e-10, d["momentum_balance_error"]
assert d["gas_mass_error"] < 1e-12, d["gas_mass_error"]
assert abs(d["u_gas_m_s"] - 0.515) < 1e-15
# the gas step: K DEM steps per gas step, at most the stable step (0.9 of the viscous limit with
# riser.gas_viscous_safety, the default 1); drag Courant number positive and, in this unclustered
# tiny run, below 1 (the cap riser.gas_drag_courant = 1 uses the coefficients at the gas step's
# start and the summary those at its end, so a clustered run can report slightly above 1)
assert 0 < d["gas_dt_mean_s"] <= 0.9 * 1.0 / (2 * 4 / 3 * 1.8335e-5 / 0.97 * 3 / 128e-6**2) * 1.001, d["gas_dt_mean_s"]
assert d["intervals_per_gas_step"] == 1 and d["gas_scheme"] == "heun_incremental", (d["intervals_per_gas_step"], d["gas_scheme"])
assert abs(d["coupling_interval_mean_s"] - d["gas_dt_mean_s"]) <= 1e-15 * d["gas_dt_mean_s"]
assert 0 < d["gas_drag_courant_max"] < 1, d["gas_drag_courant_max"]
PY
checks=$((checks + 1))
# two coupling intervals per gas step: the summary says so and each interval is half the gas step
# shellcheck disable=SC2086
expect_rc 0 "tiny run, M = 2" -- "$CLI" riser-dem --eps-s 0.01 --out "$TMP/m2" --duration 0.004 $TINY --set riser.intervals_per_gas_step=2 --json
python3 - "$TMP/out" <<'PY' || { echo "FAIL: M = 2 keys of the tiny run"; fails=$((fails + 1)); }
import json, sys
d = json.load(open(sys.argv[1]))
assert d["intervals_per_gas_step"] == 2, d["intervals_per_gas_step"]
assert abs(2 * d["coupling_interval_mean_s"] - d["gas_dt_mean_s"]) <= 1e-15 * d["gas_dt_mean_s"], d
assert d["momentum_balance_error"] < 1e-10 and d["gas_mass_error"] < 1e-12
PY
checks=$((checks + 1))
# bad input: exit 2, the message names the option, its value and the range; nothing written
bad() {
  local what=$1 msg=$2; shift 3
  expect_rc 2 "$what" -- "$@" && expect_fgrep "$TMP/err" "$msg" "$what: message"
  expect_absent "$TMP/none" "$what: nothing written"
}
bad "--eps-s 0" "--eps-s = 0: must be in (0, 0.64)" -- "$CLI" riser-dem --eps-s 0 --out "$TMP/none"
bad "--eps-s 0.7" "--eps-s = 0.7: must be in (0, 0.64)" -- "$CLI" riser-dem --eps-s 0.7 --out "$TMP/none"
bad "--particles 0" "--particles = 0: must be in [1, 1e+07]" -- "$CLI" riser-dem --particles 0 --out "$TMP/none"
bad "--particles -5" "--particles = -5: must be in [1, 1e+07]" -- "$CLI" riser-dem --particles -5 --out "$TMP/none"
bad "--duration -1" "--duration = -1: must be in (0, 1000]" -- "$CLI" riser-dem --eps-s 0.01 --duration -1 --out "$TMP/none"
bad "--threads -1" "--threads = -1: must be in [0, inf)" -- "$CLI" riser-dem --eps-s 0.01 --threads -1 --out "$TMP/none"
bad "--replicate -1" "--replicate = -1: must be in [0, inf)" -- "$CLI" riser-dem --eps-s 0.01 --replicate -1 --out "$TMP/none"
bad "riser.gas_cfl 2" "riser.gas_cfl = 2 (from --set): must be in (0, 1]" -- "$CLI" riser-dem --eps-s 0.01 --set riser.gas_cfl=2 --out "$TMP/none"
bad "riser.gas_scheme rk4" 'riser.gas_scheme = "rk4" (from --set): must be one of {heun, euler, heun_incremental}' -- "$CLI" riser-dem --eps-s 0.01 --set riser.gas_scheme=rk4 --out "$TMP/none"
bad "riser.intervals_per_gas_step 0" "riser.intervals_per_gas_step = 0 (from --set): must be in [1, 16]" -- "$CLI" riser-dem --eps-s 0.01 --set riser.intervals_per_gas_step=0 --out "$TMP/none"
bad "--snapshots 0" "--snapshots = 0: must be in (0, inf)" -- "$CLI" riser-dem --eps-s 0.01 --snapshots 0 --out "$TMP/none"
bad "--cohesion maybe" "--cohesion = maybe: must be on or off" -- "$CLI" riser-dem --eps-s 0.01 --cohesion maybe --out "$TMP/none"
bad "no --eps-s" "riser-dem needs --eps-s X" -- "$CLI" riser-dem --out "$TMP/none"
bad "no --out" "riser-dem needs --out DIR" -- "$CLI" riser-dem --eps-s 0.01
bad "--resume of nothing" "--resume $TMP/none: no $TMP/none/checkpoint.json" -- "$CLI" riser-dem --resume "$TMP/none"
bad "--resume with --eps-s" "do not give --eps-s" -- "$CLI" riser-dem --resume "$TMP/a" --eps-s 0.02
# stopped after the checkpoint at 2 ms, resumed: identical to the uninterrupted run
# shellcheck disable=SC2086
expect_rc 0 "stopped run" -- "$CLI" riser-dem --eps-s 0.01 --out "$TMP/b" --duration 0.004 $TINY --stop-after 0.002 --json
expect_grep "$TMP/out" '"finished": false' "stopped run says it is not finished"
expect_rc 0 "resume" -- "$CLI" riser-dem --resume "$TMP/b" --json
checks=$((checks + 1))
if ! diff <(grep -v '^#' "$TMP/a/timeseries.csv") <(grep -v '^#' "$TMP/b/timeseries.csv") >/dev/null; then
  echo "FAIL: resumed time series differs from the uninterrupted one"; fails=$((fails + 1))
fi
python3 - "$TMP/a/summary.json" "$TMP/b/summary.json" <<'PY' || { echo "FAIL: resumed summary differs"; fails=$((fails + 1)); }
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
skip = {"particle_steps_per_second", "wall_s", "cost_s"}
diff = [k for k in a if k not in skip and a[k] != b.get(k)]
assert not diff, diff
PY
checks=$((checks + 1))
expect_rc 0 "resume of a finished run" -- "$CLI" riser-dem --resume "$TMP/a" --json
# snapshots: legacy VTK files and ParaView's .vtk.series index with the simulated times, kept
# whole across a resume, also from a checkpoint written before the index existed (the times are
# then read back from the snapshots' headers)
# shellcheck disable=SC2086
expect_rc 0 "snapshot run, stopped" -- "$CLI" riser-dem --eps-s 0.01 --out "$TMP/s" --duration 0.004 $TINY --snapshots 0.001 --stop-after 0.002
python3 - "$TMP/s/checkpoint.json" <<'PY' || { echo "FAIL: could not strip snapshot_times"; fails=$((fails + 1)); }
import json, sys
d = json.load(open(sys.argv[1])); del d["snapshot_times"]; json.dump(d, open(sys.argv[1], "w"))
PY
expect_rc 0 "snapshot run, resumed from an old-format checkpoint" -- "$CLI" riser-dem --resume "$TMP/s"
python3 - "$TMP/s" <<'PY' || { echo "FAIL: snapshot series"; fails=$((fails + 1)); }
import json, os, sys
d = sys.argv[1]
for kind in ("particles", "gas"):
    s = json.load(open(os.path.join(d, "snapshots", kind + ".vtk.series")))
    assert s["file-series-version"] == "1.0"
    names = [f["name"] for f in s["files"]]
    times = [f["time"] for f in s["files"]]
    assert names == ["%s_%06d.vtk" % (kind, k) for k in range(5)], names
    for n, t in zip(names, times):
        head = open(os.path.join(d, "snapshots", n)).read(200).splitlines()[1]
        assert abs(float(head.split("t = ")[1].split()[0]) - t) <= 1e-8 * max(t, 1e-3), (n, t, head)
    assert all(abs(t - 1e-3 * k) < 1.1e-3 for k, t in enumerate(times)) and times == sorted(times), times
PY
checks=$((checks + 1))
finish
