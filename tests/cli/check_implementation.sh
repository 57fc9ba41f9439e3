# docs/check-your-implementation.md: the independent examples under docs/examples/ pass `cohbench
# compare`, and deliberately wrong variants fail with the column and row named: the drag law
# (drag_bso.py, App. A with the ERRATA) against reference-data/drag-bso.csv, its printed-F1 variant
# (F1 = sqrt(phi/2)/40); the capillary bridge; a Lees-Edwards pair loop and the same loop without
# the image velocity in the damping.
. "$(dirname "$0")/lib.sh"
REF="$SRC/reference-data/drag-bso.csv"
python3 "$SRC/docs/examples/drag_bso.py" >"$TMP/mine.csv" || { echo "FAIL: example did not run"; exit 1; }
python3 "$SRC/docs/examples/drag_bso.py" --printed-f1 >"$TMP/wrong.csv" || { echo "FAIL: wrong variant did not run"; exit 1; }
expect_rc 0 "the independent drag example passes compare" -- "$CLI" compare "$TMP/mine.csv" "$REF"
expect_grep "$TMP/out" "PASS (0 out of tolerance)" "prints PASS"
# --worst 1000: list every excess (the default 10 are the worst, here Re_transition, which the typo moves most)
expect_rc 1 "the printed-F1 variant fails compare" -- "$CLI" compare "$TMP/wrong.csv" "$REF" --worst 1000
expect_grep "$TMP/out" "FAIL" "prints FAIL"
# an excess names its rows and the F1 column; phi = 0.0100...02 is rows 46-54, whose nine Re
# share one F1, so compare prints them as one group ("9 rows (46, ..., 54) column F1: ...")
expect_grep "$TMP/out" "^  [0-9]* rows ([0-9, ]*) column F1: candidate" "an excess names rows and column F1"
expect_grep "$TMP/out" "^  9 rows (46, 47, 48, 49, 50, 51, 52, 53, 54) column F1: " "the phi just above 0.01 rows are named"
expect_grep "$TMP/out" "inputs of row 46: phi=0.010000000000000002, Re=0" "the failing row's inputs are printed"
expect_rc 1 "the printed-F1 variant fails compare (--json)" -- "$CLI" compare "$TMP/wrong.csv" "$REF" --json --worst 1000
checks=$((checks + 1))
if ! python3 - "$TMP/out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cols = {e["column"] for e in d["excesses"]}
assert not d["passed"] and "F1" in cols and all(isinstance(e["row"], int) for e in d["excesses"]), (d["passed"], cols)
# rows with phi <= 0.01 or phi > 0.1 do not use the F1 typo: no excess may name them
bad = [e for e in d["excesses"] if e["column"] == "F1" and not 46 <= e["row"] <= 117]
assert not bad, bad
PY
then echo "FAIL: --json excesses do not name F1 rows as expected"; fails=$((fails + 1)); fi
# Two more independent examples: the capillary bridge (Eqs. 2-7) on the reference D grid, and a
# brute-force Lees-Edwards pair loop (Table 2 + the bridge) on the reference configuration.
python3 "$SRC/docs/examples/capillary_bridge.py" "$SRC/reference-data/capillary-bridge-force.csv" >"$TMP/cap.csv" ||
  { echo "FAIL: capillary example did not run"; fails=$((fails + 1)); }
expect_rc 0 "the independent capillary example passes compare" -- "$CLI" compare "$TMP/cap.csv" "$SRC/reference-data/capillary-bridge-force.csv"
python3 "$SRC/docs/examples/dem_pair_loop.py" "$SRC/reference-data/dem-lees-edwards-forces.csv" >"$TMP/forces.csv" ||
  { echo "FAIL: pair-loop example did not run"; fails=$((fails + 1)); }
expect_rc 0 "the independent pair loop passes compare" -- "$CLI" compare "$TMP/forces.csv" "$SRC/reference-data/dem-lees-edwards-forces.csv"
# ... and a pair loop that forgets the Lees-Edwards image velocity in the damping is caught
sed 's/ - s \* rate \* box) \* nx/) * nx/' "$SRC/docs/examples/dem_pair_loop.py" >"$TMP/dem_pair_loop_no_image_velocity.py"
cp "$SRC/docs/examples/capillary_bridge.py" "$TMP/"
grep -q ' - s \* rate \* box' "$TMP/dem_pair_loop_no_image_velocity.py" && { echo "FAIL: sed did not remove the image velocity"; fails=$((fails + 1)); }
python3 "$TMP/dem_pair_loop_no_image_velocity.py" "$SRC/reference-data/dem-lees-edwards-forces.csv" >"$TMP/forces_wrong.csv"
expect_rc 1 "the pair loop without the LE image velocity fails compare" -- "$CLI" compare "$TMP/forces_wrong.csv" "$SRC/reference-data/dem-lees-edwards-forces.csv"
expect_grep "$TMP/out" "^  \(row [0-9]*\|[0-9]* rows ([0-9, .]*)\) column f[xyz]_N: candidate" "an excess names its row and a force column"
# Every reference file is self-describing and listed: a generated file has its '# inputs:' line
# (the hand-authored fixture has no generator; full-ensemble-continuum-inputs.csv comes from the
# long DEM ensemble, whose generator writes the line at its next regeneration), and the page
# names every file.
for f in "$SRC"/reference-data/*.csv; do
  b=$(basename "$f")
  checks=$((checks + 1))
  case "$b" in sample-continuum-inputs.csv | full-ensemble-continuum-inputs.csv) ;; *)
    grep -q '^# inputs: ' "$f" || { echo "FAIL: $b has no '# inputs:' line"; fails=$((fails + 1)); } ;;
  esac
  grep -qF "\`$b\`" "$SRC/docs/check-your-implementation.md" ||
    { echo "FAIL: docs/check-your-implementation.md does not list $b"; fails=$((fails + 1)); }
done
finish
