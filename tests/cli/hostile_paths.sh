#!/usr/bin/env bash
# Hostile path names: every path option of the commands that draw or write (figure4 included)
# takes names with quotes, spaces, $( ), backticks, newlines and non-ASCII bytes as plain names. No shell ever sees them: no
# PWNED file appears anywhere, and gnuplot (run with an argument vector in the output folder) draws
# every figure. An --out that is not valid UTF-8 is refused before any work, nothing written.
. "$(dirname "$0")/lib.sh"
CLI=$(cd "$(dirname "$CLI")" && pwd)/$(basename "$CLI")
SRC=$(cd "$SRC" && pwd)
IN="$SRC/reference-data/sample-continuum-inputs.csv"
cd "$TMP" || exit 1
INJECT="x'; touch PWNED; echo '"
OBRIEN="runs/O'Brien"
NL=$'new\nline'
MIXED="mixed \$(touch PWNED2) \`touch PWNED3\` \"dq\" sp ace données-π"
HAVE_GP=0
command -v gnuplot >/dev/null 2>&1 && HAVE_GP=1
# expect_png DIR FILE DESCRIPTION : the figure exists when gnuplot is installed
expect_png() {
  checks=$((checks + 1))
  if [ "$HAVE_GP" = 1 ] && [ ! -s "$1/$2" ]; then echo "FAIL: $3: no $2 in [$1]"; fails=$((fails + 1)); fi
}
no_pwned() {
  checks=$((checks + 1))
  local found
  found=$(find "$TMP" "$SRC" -maxdepth 6 -name 'PWNED*' 2>/dev/null)
  if [ -n "$found" ]; then echo "FAIL: $1: a shell ran user text: $found"; fails=$((fails + 1)); fi
}

for d in "$INJECT" "$OBRIEN" "$NL" "$MIXED"; do
  label=$(printf '%q' "$d")
  # collide --sweep: CSV, gnuplot script, PNG
  expect_rc 0 "collide --sweep --out $label" -- "$CLI" collide --sweep --quick --out "$d/collide" --json
  expect_png "$d/collide" collide_sweep.png "collide --out $label draws"
  # riser-continuum: a hostile --inputs and --scene as well
  mkdir -p "$d/in"
  cp "$IN" "$d/in/inputs.csv"
  printf '[continuum]\nsteady_tol = 1e-6\n' > "$d/in/scene.toml"
  expect_rc 0 "riser-continuum --out $label" -- "$CLI" riser-continuum --inputs "$d/in/inputs.csv" --scene "$d/in/scene.toml" \
    --eps-s 0.0125 --out "$d/rc" --json
  expect_png "$d/rc" figure4_continuum.png "riser-continuum --out $label draws"
  # verify: the case's plot.gp runs in the case folder
  expect_rc 0 "verify --out $label" -- "$CLI" verify --quick --filter '^V-KT-001$' --out "$d/verify" --json
  expect_png "$d/verify/V-KT-001" V-KT-001.png "verify --out $label draws"
  no_pwned "$label"
done

# shear, extract and resume through the hostile names (a shear run is seconds at --quick)
expect_rc 0 "shear --out (injection)" -- "$CLI" shear --quick --replicate 1 --out "$INJECT/run" --json
expect_rc 0 "shear --out O'Brien" -- "$CLI" shear --quick --out "$OBRIEN/r0" --stop-after-steps 3000 --json
expect_rc 0 "shear --resume O'Brien" -- "$CLI" shear --resume "$OBRIEN/r0" --json
expect_fgrep "$TMP/out" '"finished": true' "resumed O'Brien run finished"
expect_rc 0 "extract O'Brien --out (injection)" -- "$CLI" extract "$OBRIEN/r0" "$INJECT/run" --out "$INJECT/ext" --quick --json
for f in continuum_inputs.csv extract.json; do
  checks=$((checks + 1)); [ -s "$INJECT/ext/$f" ] || { echo "FAIL: extract wrote no $f"; fails=$((fails + 1)); }
done
expect_png "$INJECT/ext" figure3.png "extract --out (injection) draws figure3"
expect_png "$INJECT/ext" figure3_paper.png "extract --out (injection) draws figure3_paper"
expect_rc 0 "extract into a newline name" -- "$CLI" extract "$OBRIEN/r0" --out "$NL/ext" --quick --json
expect_png "$NL/ext" figure3.png "extract --out newline draws"
# riser-dem: a tiny box
TINY="--set riser.width=0.001024 --set riser.height=0.002048 --set riser.output_interval=2e-4 --set riser.checkpoint_interval=1e-3"
# shellcheck disable=SC2086
expect_rc 0 "riser-dem --out (mixed)" -- "$CLI" riser-dem --eps-s 0.01 --duration 0.002 $TINY --out "$MIXED/rdem" --json
checks=$((checks + 1)); [ -s "$MIXED/rdem/summary.json" ] || { echo "FAIL: riser-dem wrote no summary.json"; fails=$((fails + 1)); }
# figure4 in the same tiny box: its DEM run, tables and both panels under a hostile --out
# shellcheck disable=SC2086
expect_rc 0 "figure4 --out (injection)" -- "$CLI" figure4 --quick --eps-s 0.01 --jobs 1 --input-samples 0 $TINY \
  --out "$INJECT/f4" --json
expect_png "$INJECT/f4" figure4a.png "figure4 --out (injection) draws figure4a"
expect_png "$INJECT/f4" figure4b.png "figure4 --out (injection) draws figure4b"
# reference regenerate --out
expect_rc 0 "reference regenerate --out (mixed)" -- "$CLI" reference regenerate --only '^drag-bso$' --out "$MIXED/ref"
no_pwned "shear/extract/riser-dem/figure4/reference"

# An --out that is not valid UTF-8 is refused before any work: exit 2, nothing written.
BAD=$'bad\xff\xfeout'
expect_rc 2 "shear --out invalid UTF-8" -- "$CLI" shear --quick --out "$BAD"
expect_fgrep "$TMP/err" "--out: the path is not valid UTF-8" "the message names --out"
expect_absent "$BAD" "shear with an invalid UTF-8 --out wrote nothing"
expect_rc 2 "riser-continuum --out invalid UTF-8" -- "$CLI" riser-continuum --inputs "$IN" --eps-s 0.0125 --out "$BAD"
expect_absent "$BAD" "riser-continuum with an invalid UTF-8 --out wrote nothing"
expect_rc 2 "shear --resume invalid UTF-8" -- "$CLI" shear --resume "$BAD"
expect_fgrep "$TMP/err" "--resume: the path is not valid UTF-8" "the message names --resume"
finish
