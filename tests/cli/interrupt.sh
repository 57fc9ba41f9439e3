#!/usr/bin/env bash
# SIGINT/SIGTERM during shear, riser-dem and figure4: the step in progress finishes, a final checkpoint is
# written (with the wall time spent so far), the command says where it is and how to resume and exits
# 130 (SIGINT) or 143 (SIGTERM); the resumed run ends identical to an uninterrupted one.
. "$(dirname "$0")/lib.sh"
TINY="--set riser.width=0.001024 --set riser.height=0.002048 --set riser.output_interval=2e-4 --set riser.checkpoint_interval=1e-3"
# interrupt SIGNAL DIR -- command... : starts it, waits for its first checkpoint, sends SIGNAL; rc in $TMP/rc
interrupt() {
  local sig=$1 dir=$2
  shift 3
  "$@" >"$TMP/out" 2>"$TMP/err" &
  local pid=$! k=0
  while [ ! -s "$dir/checkpoint.json" ] && [ $k -lt 600 ] && kill -0 "$pid" 2>/dev/null; do sleep 0.1; k=$((k + 1)); done
  kill "-$sig" "$pid" 2>/dev/null
  { wait "$pid"; } 2>/dev/null
  echo $? > "$TMP/rc"
}
# same_stats A B : stats.json equal but for wall-clock and folder fields
same_stats() {
  checks=$((checks + 1))
  python3 - "$1/stats.json" "$2/stats.json" <<'PY' || { echo "FAIL: $3"; fails=$((fails + 1)); }
import json, sys
def clean(x):
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items() if not (k.startswith("wall") or k in ("out", "resumed", "cost_s", "cost_split_s", "run_commits", "date", "particle_steps_per_second"))}
    if isinstance(x, list):
        return [clean(v) for v in x]
    return x
a, b = (clean(json.load(open(f))) for f in sys.argv[1:3])
if a != b:
    for k in sorted(set(a) | set(b)):
        if a.get(k) != b.get(k): print("  differs:", k)
    sys.exit(1)
PY
}
cp_field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

# shear, SIGINT
# Each run is long enough (about 1 s here) that the signal, sent within 0.1 s of its first
# checkpoint, arrives mid-run: with 3 quick oscillations and the default 0.1 s checkpoint
# interval the first checkpoint came at the end and the run could finish before the signal.
SHEAR="--quick --oscillations 20 --seed 5 --set shear.checkpoint_interval=0.005"
# shellcheck disable=SC2086
interrupt INT "$TMP/s" -- "$CLI" shear $SHEAR --out "$TMP/s"
checks=$((checks + 1)); [ "$(cat "$TMP/rc")" = 130 ] || { echo "FAIL: shear SIGINT exit $(cat "$TMP/rc"), expected 130"; fails=$((fails + 1)); }
expect_fgrep "$TMP/err" "interrupted by SIGINT" "shear says it was interrupted"
expect_fgrep "$TMP/err" "$TMP/s/checkpoint.json" "shear says where the checkpoint is"
expect_fgrep "$TMP/err" "cohbench shear --resume $TMP/s" "shear says how to resume"
checks=$((checks + 1))
[ "$(cp_field "$TMP/s/checkpoint.json" finished)" = False ] || { echo "FAIL: shear checkpoint not unfinished"; fails=$((fails + 1)); }
checks=$((checks + 1))
python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['wall_s'] > 0 else 1)" "$TMP/s/checkpoint.json" ||
  { echo "FAIL: the interrupted shear checkpoint has wall_s = 0"; fails=$((fails + 1)); }
W0=$(cp_field "$TMP/s/checkpoint.json" wall_s)
expect_rc 0 "shear resume" -- "$CLI" shear --resume "$TMP/s" --json
checks=$((checks + 1))
python3 - "$TMP/out" "$W0" <<'PY' || { echo "FAIL: the resumed shear run lost the killed process's wall time"; fails=$((fails + 1)); }
import json, sys
j = json.load(open(sys.argv[1])); w0 = float(sys.argv[2])
# the total keeps the interrupted process's time (to the clock reads between the two figures)
sys.exit(0 if j["finished"] and w0 > 0 and abs(j["wall_s_total"] - j["wall_s_this_process"] - w0) < 1e-3 + 1e-3 * w0 else 1)
PY
# shellcheck disable=SC2086
expect_rc 0 "shear uninterrupted" -- "$CLI" shear $SHEAR --out "$TMP/s_ref" --json
same_stats "$TMP/s" "$TMP/s_ref" "interrupted + resumed shear differs from the uninterrupted run"

# shear periodic checkpoints carry the wall time too (a SIGKILL keeps it)
# shellcheck disable=SC2086
interrupt KILL "$TMP/k" -- "$CLI" shear $SHEAR --out "$TMP/k"
checks=$((checks + 1))
python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['wall_s'] > 0 else 1)" "$TMP/k/checkpoint.json" ||
  { echo "FAIL: a periodic shear checkpoint has wall_s = 0"; fails=$((fails + 1)); }

# riser-dem, SIGTERM
RD="--eps-s 0.01 --duration 0.03 $TINY"
# shellcheck disable=SC2086
interrupt TERM "$TMP/r" -- "$CLI" riser-dem $RD --out "$TMP/r"
checks=$((checks + 1)); [ "$(cat "$TMP/rc")" = 143 ] || { echo "FAIL: riser-dem SIGTERM exit $(cat "$TMP/rc"), expected 143"; fails=$((fails + 1)); }
expect_fgrep "$TMP/err" "interrupted by SIGTERM" "riser-dem says it was interrupted"
expect_fgrep "$TMP/err" "cohbench riser-dem --resume $TMP/r" "riser-dem says how to resume"
checks=$((checks + 1))
[ "$(cp_field "$TMP/r/checkpoint.json" finished)" = False ] || { echo "FAIL: riser-dem checkpoint not unfinished"; fails=$((fails + 1)); }
expect_rc 0 "riser-dem resume" -- "$CLI" riser-dem --resume "$TMP/r" --json
expect_fgrep "$TMP/out" '"finished": true' "the resumed riser-dem run finished"
# shellcheck disable=SC2086
expect_rc 0 "riser-dem uninterrupted" -- "$CLI" riser-dem $RD --out "$TMP/r_ref" --json
same_stats "$TMP/r" "$TMP/r_ref" "interrupted + resumed riser-dem differs from the uninterrupted run"
# figure4, SIGINT: its DEM run checkpoints and returns, no table is written, and the same command
# run again resumes the run and finishes
F4="--quick --eps-s 0.01 --jobs 1 --no-plots --input-samples 0 $TINY"
# shellcheck disable=SC2086
"$CLI" figure4 $F4 --out "$TMP/f4" >"$TMP/out" 2>"$TMP/err" &
pid=$! k=0
while [ -z "$(find "$TMP/f4/dem" -name checkpoint.json 2>/dev/null)" ] && [ $k -lt 600 ] && kill -0 "$pid" 2>/dev/null; do
  sleep 0.1; k=$((k + 1))
done
kill -INT "$pid" 2>/dev/null
{ wait "$pid"; } 2>/dev/null
rc=$?
checks=$((checks + 1)); [ "$rc" = 130 ] || { echo "FAIL: figure4 SIGINT exit $rc, expected 130"; fails=$((fails + 1)); }
expect_fgrep "$TMP/err" "interrupted by SIGINT" "figure4 says it was interrupted"
expect_fgrep "$TMP/err" "run the same command again to resume" "figure4 says how to resume"
expect_absent "$TMP/f4/figure4.json" "an interrupted figure4 writes no tables"
# shellcheck disable=SC2086
expect_rc 0 "figure4 rerun resumes and finishes" -- "$CLI" figure4 $F4 --out "$TMP/f4" --json
expect_fgrep "$TMP/f4/figure4.json" '"results"' "the resumed figure4 wrote its result"
finish
