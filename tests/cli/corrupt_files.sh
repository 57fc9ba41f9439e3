#!/usr/bin/env bash
# Corrupted input files name themselves: a truncated checkpoint.json, a number turned into a
# string, a missing key (shear and riser-dem --resume), a truncated or mistyped stats.json given
# to extract, and a table with a short row exit 2 with a message that names the file and the key
# (JSON pointer) or line and what was expected, and write nothing. A CSV with a UTF-8 byte-order
# mark or CRLF line ends is accepted (docs/reference-data.md). Exit codes: docs/conventions.md
# ("Input files").
. "$(dirname "$0")/lib.sh"
REF="$SRC/reference-data/scene-derived.csv"
INPUTS="$SRC/reference-data/sample-continuum-inputs.csv"

# snapshot DIR : a listing of every file under DIR with its checksum (to show nothing changed)
snapshot() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 md5sum); }
# unchanged DIR BEFORE WHAT : DIR's files are exactly those of the snapshot BEFORE
unchanged() {
  checks=$((checks + 1))
  if ! diff -q <(snapshot "$1") "$2" > /dev/null; then
    echo "FAIL: $3: files under $1 changed"; diff <(snapshot "$1") "$2" | head -5; fails=$((fails + 1))
  fi
}
# refused RC WHAT TEXT... -- command : exits RC, stderr holds every TEXT (fixed strings)
refused() {
  local rc=$1 what=$2; shift 2
  local texts=()
  while [ "$1" != "--" ]; do texts+=("$1"); shift; done
  expect_rc "$rc" "$what" -- "${@:2}" || return 0
  for t in "${texts[@]}"; do expect_fgrep "$TMP/err" "$t" "$what: message"; done
  checks=$((checks + 1))
  if grep -q "json.exception" "$TMP/err"; then echo "FAIL: $what: the JSON library's raw message"; fails=$((fails + 1)); fi
}
# edit FILE PYTHON : rewrites the JSON file FILE with d = json.load(...); PYTHON; json.dump(d)
edit() {
  python3 - "$1" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[2])
json.dump(d, open(sys.argv[1], "w"))
PY
}

# ---- shear checkpoints -----------------------------------------------------
expect_rc 0 "stopped shear run" -- "$CLI" shear --quick --out "$TMP/s" --seed 7 --stop-after-steps 3000
cp -r "$TMP/s" "$TMP/s0"
CK="$TMP/s/checkpoint.json"
size=$(stat -c %s "$CK")
head -c $((size / 2)) "$TMP/s0/checkpoint.json" > "$CK"
before=$(snapshot "$TMP/s")
refused 2 "truncated shear checkpoint" "$CK" "not valid JSON at line 1, column" "truncated" -- "$CLI" shear --resume "$TMP/s"
unchanged "$TMP/s" <(echo "$before") "truncated shear checkpoint"

cp "$TMP/s0/checkpoint.json" "$CK"
edit "$CK" 'd["dem"]["step"] = str(d["dem"]["step"])'
before=$(snapshot "$TMP/s")
refused 2 "shear checkpoint: a number turned into a string" "$CK" "/dem/step" "expected an integer" "found string" \
  -- "$CLI" shear --resume "$TMP/s"
unchanged "$TMP/s" <(echo "$before") "shear checkpoint: a number turned into a string"

cp "$TMP/s0/checkpoint.json" "$CK"
edit "$CK" 'del d["statistics"]["block_n"]'
before=$(snapshot "$TMP/s")
refused 2 "shear checkpoint: a missing key" "$CK" "/statistics" 'key "block_n" is missing' -- "$CLI" shear --resume "$TMP/s"
unchanged "$TMP/s" <(echo "$before") "shear checkpoint: a missing key"

cp "$TMP/s0/checkpoint.json" "$CK"
edit "$CK" 'd["dem"]["x"] = d["dem"]["x"][:-1]'
refused 2 "shear checkpoint: an array one short" "$CK" "/dem/x" "expected one per particle" -- "$CLI" shear --resume "$TMP/s"

# ---- riser-dem checkpoints -------------------------------------------------
TINY="--set riser.width=0.001024 --set riser.height=0.002048 --set riser.output_interval=2e-4 --set riser.checkpoint_interval=1e-3"
expect_rc 0 "stopped riser-dem run" -- "$CLI" riser-dem --eps-s 0.01 --out "$TMP/r" --duration 0.004 $TINY --stop-after 0.002
cp -r "$TMP/r" "$TMP/r0"
RK="$TMP/r/checkpoint.json"
size=$(stat -c %s "$RK")
head -c $((size - 100)) "$TMP/r0/checkpoint.json" > "$RK"
before=$(snapshot "$TMP/r")
refused 2 "truncated riser-dem checkpoint" "$RK" "not valid JSON at line" "truncated" -- "$CLI" riser-dem --resume "$TMP/r"
unchanged "$TMP/r" <(echo "$before") "truncated riser-dem checkpoint"

cp "$TMP/r0/checkpoint.json" "$RK"
edit "$RK" 'd["next_output"] = str(d["next_output"])'
refused 2 "riser-dem checkpoint: a number turned into a string" "$RK" "/next_output" "expected a number" "found string" \
  -- "$CLI" riser-dem --resume "$TMP/r"
cp "$TMP/r0/checkpoint.json" "$RK"
edit "$RK" 'del d["riser"]["gas"]'
before=$(snapshot "$TMP/r")
refused 2 "riser-dem checkpoint: a missing key" "$RK" "/riser" 'key "gas" is missing' -- "$CLI" riser-dem --resume "$TMP/r"
unchanged "$TMP/r" <(echo "$before") "riser-dem checkpoint: a missing key"

# ---- stats.json given to extract ---------------------------------------------
# A small but complete stats.json (format cohbench-shear-stats/1, docs/shear-statistics.md).
mkdir -p "$TMP/x/run"
python3 - "$TMP/x/run/stats.json" <<'PY'
import json, sys
pairs = [{"i": 1, "j": 1, "collisions": 10, "agglomerations": 4, "breakages": 1}]
iv = {"shear_rate_s": 75.0, "sampled_time_s": 1.0, "exposure_m3_s": 1e-9, "theta_particle_m2_s2": 1e-4,
      "theta_by_size_m2_s2": [1e-4], "mean_number_density_m3": [1e10], "pairs": pairs}
d = {"format": "cohbench-shear-stats/1", "sizes": 1, "particles": 100, "box_volume_m3": 1e-8,
     "particle_mass_kg": 1e-9, "particle_diameter_m": 1e-4, "intervals": [iv, dict(iv, shear_rate_s=200.0)]}
json.dump(d, open(sys.argv[1], "w"), indent=2)
PY
cp "$TMP/x/run/stats.json" "$TMP/x/stats0.json"
ST="$TMP/x/run/stats.json"
lines=$(wc -l < "$TMP/x/stats0.json")
head -n $((lines / 2)) "$TMP/x/stats0.json" > "$ST"
refused 2 "truncated stats.json" "$ST" "not valid JSON at line $((lines / 2 + 1))" "truncated" \
  -- "$CLI" extract "$TMP/x/run" --out "$TMP/x/out" --quick --no-plot
expect_absent "$TMP/x/out" "truncated stats.json: no output folder"
cp "$TMP/x/stats0.json" "$ST"
edit "$ST" 'd["intervals"][1]["sampled_time_s"] = "1.0"'
refused 2 "stats.json: a number turned into a string" "$ST" "intervals[1].sampled_time_s" "must be a number" \
  -- "$CLI" extract "$TMP/x/run" --out "$TMP/x/out" --quick --no-plot
expect_absent "$TMP/x/out" "stats.json with a string: no output folder"
cp "$TMP/x/stats0.json" "$ST"
edit "$ST" 'del d["intervals"][0]["pairs"]'
refused 2 "stats.json: a missing key" "$ST" "intervals[0].pairs" "missing" \
  -- "$CLI" extract "$TMP/x/run" --out "$TMP/x/out" --quick --no-plot
expect_absent "$TMP/x/out" "stats.json without a key: no output folder"

# ---- CSV tables ------------------------------------------------------------
printf '\xef\xbb\xbf' > "$TMP/bom.csv"; cat "$REF" >> "$TMP/bom.csv"
sed 's/$/\r/' "$REF" > "$TMP/crlf.csv"
{ printf '\xef\xbb\xbf'; sed 's/$/\r/' "$REF"; } > "$TMP/bom_crlf.csv"
for f in bom crlf bom_crlf; do
  expect_rc 0 "compare accepts a $f CSV" -- "$CLI" compare "$TMP/$f.csv" "$REF"
  expect_rc 0 "compare accepts a $f CSV as reference" -- "$CLI" compare "$REF" "$TMP/$f.csv"
done
{ printf '\xef\xbb\xbf'; sed 's/$/\r/' "$INPUTS"; } > "$TMP/inputs_bom_crlf.csv"
expect_rc 0 "riser-continuum accepts a BOM + CRLF inputs table" -- \
  "$CLI" riser-continuum --inputs "$TMP/inputs_bom_crlf.csv" --eps-s 0.0125 --json
# a short row names the file and the line
hdr=$(grep -c '^#' "$REF")
awk -v n=$((hdr + 3)) 'NR == n { sub(/,[^,]*$/, "") } { print }' "$REF" > "$TMP/short.csv"
refused 2 "a table with a short row" "$TMP/short.csv:$((hdr + 3)):" "cells, header has" -- "$CLI" compare "$TMP/short.csv" "$REF"
# a truncated continuum-inputs table (a pair missing) names the file and the pair
head -n -1 "$INPUTS" > "$TMP/inputs_cut.csv"
mkdir -p "$TMP/rc"
refused 2 "a truncated inputs table" "$TMP/inputs_cut.csv" "is missing" \
  -- "$CLI" riser-continuum --inputs "$TMP/inputs_cut.csv" --eps-s 0.0125 --out "$TMP/rc/out"
expect_absent "$TMP/rc/out" "truncated inputs table: no output folder"
finish
