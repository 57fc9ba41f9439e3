#!/bin/sh
# Cost of `cohbench riser-dem` in a developed flow: resumes copies of a
# finished run's checkpoint for SEGMENT more seconds of simulated time and prints the segment's
# cost split (cost_s and wall_s of the resumed run minus those stored in the checkpoint), so that
# the gas and the coupling are timed on the clustered eps_g field of a developed riser instead of
# the uniform one of a run from rest. step_s is the sum of the split (the coupled steps without the
# checkpoint I/O of the resume), and the shares are of it. Several builds are run alternately (A B A B ...) so that
# their ratios are taken in the same minutes of a shared machine.
# Usage: benchmarks/riser_dem_developed.sh RUN_DIR CLI [CLI ...] ; env SEGMENT (default 0.004 s),
# REPEATS (default 2), RISER_KEYS (e.g. 'gas_scheme="euler"': keys of the checkpoint's [riser] table
# changed for the segment, ';'-separated, added to [riser] when the checkpoint predates them; default none). RUN_DIR: a finished `riser-dem` run (its checkpoint.json; e.g.
# `cohbench riser-dem --eps-s 0.0075 --duration 0.15 --out RUN_DIR`). The CLIs must read that
# checkpoint's format. Results: benchmarks/results/riser_dem.md.
set -eu
RUN=$1
shift
SEGMENT=${SEGMENT:-0.004}
REPEATS=${REPEATS:-2}
echo "cli,repeat,particles,gas_steps,pressure_iterations_per_gas_step,wall_s,pairs_s,neighbours_s,integration_s,hook_s,gas_s,coupling_s,step_s,gas_share_of_step,coupling_share_of_step"
r=1
while [ "$r" -le "$REPEATS" ]; do
  for CLI in "$@"; do
    d=$(mktemp -d)
    python3 - "$RUN/checkpoint.json" "$d/checkpoint.json" "$SEGMENT" "${RISER_KEYS:-}" <<'PY'
import json, re, sys
j = json.load(open(sys.argv[1]))
t = j["scene_toml"]
m = re.search(r"^duration = (\S+)$", t, re.M)
d = float(m.group(1))
t = t[:m.start()] + "duration = %r" % (d + float(sys.argv[3])) + t[m.end():]
t = re.sub(r"^averaging_start = .*$", "averaging_start = %r" % d, t, flags=re.M)
for kv in filter(None, sys.argv[4].split(";")):  # RISER_KEYS: riser.* keys changed for the segment
    k, v = kv.split("=", 1)
    t, n = re.subn(r"^%s = .*$" % re.escape(k), "%s = %s" % (k, v), t, flags=re.M)
    if n == 0 and re.search(r"^\[riser\]$", t, re.M):  # a key newer than the checkpoint: add it
        t, n = re.subn(r"^\[riser\]$", "[riser]\n%s = %s" % (k, v), t, count=1, flags=re.M)
    if n != 1:
        sys.exit("RISER_KEYS: key %s is not in the checkpoint's scene" % k)
j["scene_toml"] = t
j["finished"] = False
json.dump(j, open(sys.argv[2], "w"))
PY
    "$CLI" riser-dem --resume "$d" --json > "$d/out.json"
    python3 - "$RUN/checkpoint.json" "$d/out.json" "$d/checkpoint.json" "$CLI" "$r" <<'PY'
import json, sys
cp0 = json.load(open(sys.argv[1])); out = json.load(open(sys.argv[2])); cp1 = json.load(open(sys.argv[3]))
keys = ("pairs", "neighbours", "integration", "external_force_hook", "gas", "coupling_transfer")
c0 = cp0["cost_s"]
c0 = dict(zip(keys, c0)) if isinstance(c0, list) else c0
seg = [out["cost_s"][k] - c0[k] for k in keys]
wall = out["wall_s"] - cp0["wall_s"]
it = cp1["riser"]["pressure_iterations"] - cp0["riser"]["pressure_iterations"]
steps = cp1["riser"]["gas"]["steps"] - cp0["riser"]["gas"]["steps"]
print(",".join([sys.argv[4], sys.argv[5], str(out["particles"]), str(steps), "%.2f" % (it / max(steps, 1)), "%.2f" % wall] +
               ["%.2f" % v for v in seg] + ["%.2f" % sum(seg), "%.3f" % (seg[4] / sum(seg)), "%.3f" % (seg[5] / sum(seg))]))
PY
    rm -rf "$d"
  done
  r=$((r + 1))
done
