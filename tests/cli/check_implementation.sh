# docs/check-your-implementation.md: the independent example (docs/examples/drag_bso.py, the App. A
# drag law with the ERRATA) passes `cohbench compare` against reference-data/drag-bso.csv, and its
# deliberately wrong variant (the printed F1 = sqrt(phi/2)/40) fails with the column and row named.
. "$(dirname "$0")/lib.sh"
REF="$SRC/reference-data/drag-bso.csv"
python3 "$SRC/docs/examples/drag_bso.py" >"$TMP/mine.csv" || { echo "FAIL: example did not run"; exit 1; }
python3 "$SRC/docs/examples/drag_bso.py" --printed-f1 >"$TMP/wrong.csv" || { echo "FAIL: wrong variant did not run"; exit 1; }
expect_rc 0 "the independent drag example passes compare" -- "$CLI" compare "$TMP/mine.csv" "$REF"
expect_grep "$TMP/out" "PASS (0 out of tolerance)" "prints PASS"
# --worst 1000: list every excess (the default 10 are the worst, here Re_transition, which the typo moves most)
expect_rc 1 "the printed-F1 variant fails compare" -- "$CLI" compare "$TMP/wrong.csv" "$REF" --worst 1000
expect_grep "$TMP/out" "FAIL" "prints FAIL"
# an excess names its row and the F1 column; phi = 0.0100...02 is rows 46-54
expect_grep "$TMP/out" "^  row [0-9][0-9]* column F1: candidate" "an excess names row and column F1"
expect_grep "$TMP/out" "^  row 4[6-9] column F1: \|^  row 5[0-4] column F1: " "the phi just above 0.01 rows are named"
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
finish
