#!/usr/bin/env bash
# The run-folder rule (docs/conventions.md, "Run folders"): no command silently replaces a finished
# or unfinished run, or another command's outputs. Each refusal exits 2 naming the folder and what it
# holds, and leaves every file as it was; --resume continues, --overwrite replaces.
. "$(dirname "$0")/lib.sh"
IN="$SRC/reference-data/sample-continuum-inputs.csv"
TINY="--set riser.width=0.001024 --set riser.height=0.002048 --set riser.output_interval=2e-4 --set riser.checkpoint_interval=1e-3"
sums() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 md5sum); }
# refused WHAT DIR MESSAGE -- command... : exit 2, the message, and DIR byte for byte unchanged
refused() {
  local what=$1 dir=$2 msg=$3
  shift 3
  sums "$dir" > "$TMP/before"
  expect_rc 2 "$what" "$@"
  expect_fgrep "$TMP/err" "$dir" "$what: the message names the folder"
  expect_fgrep "$TMP/err" "$msg" "$what: the message says what the folder holds"
  sums "$dir" > "$TMP/after"
  checks=$((checks + 1))
  cmp -s "$TMP/before" "$TMP/after" || { echo "FAIL: $what: the folder changed"; diff "$TMP/before" "$TMP/after" | head; fails=$((fails + 1)); }
}

expect_rc 0 "finished shear run" -- "$CLI" shear --quick --out "$TMP/shear" --json
expect_rc 0 "unfinished shear run" -- "$CLI" shear --quick --out "$TMP/shear_part" --stop-after-steps 3000 --json
# shellcheck disable=SC2086
expect_rc 0 "unfinished riser-dem run" -- "$CLI" riser-dem --eps-s 0.01 --duration 0.004 $TINY --stop-after 0.001 --out "$TMP/rdem_part" --json
expect_rc 0 "extract output" -- "$CLI" extract "$TMP/shear" --out "$TMP/ext" --quick --no-plot --json

# shellcheck disable=SC2086
refused "riser-dem --out <finished shear run>" "$TMP/shear" "holds a finished shear run" -- \
  "$CLI" riser-dem --eps-s 0.01 --duration 0.002 $TINY --out "$TMP/shear"
expect_fgrep "$TMP/err" "--overwrite" "the refusal names --overwrite"
refused "shear --out <unfinished shear run>" "$TMP/shear_part" "holds an unfinished shear run" -- \
  "$CLI" shear --quick --out "$TMP/shear_part"
expect_fgrep "$TMP/err" "cohbench shear --resume $TMP/shear_part" "the refusal says how to resume"
refused "shear --out <finished shear run>" "$TMP/shear" "holds a finished shear run" -- "$CLI" shear --quick --out "$TMP/shear"
# shellcheck disable=SC2086
refused "riser-dem --eps-s 0.02 --out <unfinished 0.01 run>" "$TMP/rdem_part" "holds an unfinished riser-dem run" -- \
  "$CLI" riser-dem --eps-s 0.02 --duration 0.004 $TINY --out "$TMP/rdem_part"
expect_fgrep "$TMP/err" "cohbench riser-dem --resume $TMP/rdem_part" "the refusal says how to resume"
refused "shear --out <riser-dem run>" "$TMP/rdem_part" "holds an unfinished riser-dem run" -- "$CLI" shear --quick --out "$TMP/rdem_part"
refused "extract --out <shear run>" "$TMP/shear" "holds a finished shear run" -- "$CLI" extract "$TMP/shear" --out "$TMP/shear" --quick
refused "riser-continuum --out <riser-dem run>" "$TMP/rdem_part" "riser-dem run" -- \
  "$CLI" riser-continuum --inputs "$IN" --eps-s 0.0125 --out "$TMP/rdem_part"
refused "collide --sweep --out <shear run>" "$TMP/shear" "shear run" -- "$CLI" collide --sweep --quick --out "$TMP/shear"
refused "verify --out <shear run>" "$TMP/shear" "shear run" -- "$CLI" verify --quick --filter '^V-KT-001$' --out "$TMP/shear"
refused "figure4 --out <shear run>" "$TMP/shear" "shear run" -- "$CLI" figure4 --quick --out "$TMP/shear"
refused "riser-continuum --out <extract output>" "$TMP/ext" "cohbench extract" -- \
  "$CLI" riser-continuum --inputs "$IN" --eps-s 0.0125 --out "$TMP/ext"
refused "shear --out <extract output>" "$TMP/ext" "cohbench extract" -- "$CLI" shear --quick --out "$TMP/ext"
touch "$TMP/afile"
expect_rc 2 "--out a file" -- "$CLI" shear --quick --out "$TMP/afile"
expect_fgrep "$TMP/err" "exists and is not a folder" "an --out that is a file is named"
expect_rc 2 "--resume with --overwrite" -- "$CLI" shear --resume "$TMP/shear_part" --overwrite

# Allowed: regenerating a command's own outputs, resuming, and --overwrite.
expect_rc 0 "extract again into its own folder" -- "$CLI" extract "$TMP/shear" --out "$TMP/ext" --quick --no-plot --json
expect_rc 0 "shear --resume <unfinished run>" -- "$CLI" shear --resume "$TMP/shear_part" --json
expect_fgrep "$TMP/out" '"finished": true' "the resumed run finished"
# shellcheck disable=SC2086
expect_rc 0 "riser-dem --overwrite <finished shear run>" -- "$CLI" riser-dem --eps-s 0.01 --duration 0.002 $TINY --out "$TMP/shear" --overwrite --json
expect_fgrep "$TMP/shear/checkpoint.json" "cohbench-riser-dem-checkpoint/1" "--overwrite left a riser-dem run"
expect_fgrep "$TMP/shear/stats.json" "cohbench-riser-dem-stats/1" "--overwrite replaced stats.json"
# shellcheck disable=SC2086
expect_rc 0 "riser-dem --overwrite <unfinished run>" -- "$CLI" riser-dem --eps-s 0.02 --duration 0.002 $TINY --out "$TMP/rdem_part" --overwrite --json
expect_fgrep "$TMP/out" '"eps_s": 0.02' "the new run is the 0.02 one"
finish
