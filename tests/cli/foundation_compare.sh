# `cohbench compare` passes the unperturbed reference and catches a perturbed copy, and reports
# like a test tool: the failing rows' inputs, absolute and relative error, the tolerance used,
# identical failures grouped, exact column counts, swapped arguments and header problems explained.
. "$(dirname "$0")/lib.sh"
REF="$SRC/reference-data/scene-derived.csv"
expect_rc 0 "compare reference with itself" -- "$CLI" compare "$REF" "$REF"
expect_grep "$TMP/out" "PASS" "prints PASS"
# Perturb the 'value' of the first data row by 1e-6 relative (tolerance 1e-12).
awk -F, 'BEGIN{OFS=","} /^#/ {print; next} !h {print; h=1; next} !d {$2 = $2 * (1 + 1e-6); d=1} {print}' "$REF" >"$TMP/perturbed.csv"
expect_rc 1 "perturbed copy fails" -- "$CLI" compare "$TMP/perturbed.csv" "$REF"
expect_grep "$TMP/out" "row 1 column value" "worst row printed"
expect_rc 1 "perturbed copy fails (--json)" -- "$CLI" compare "$TMP/perturbed.csv" "$REF" --json
expect_json_keys "$TMP/out" passed excesses worst_per_column columns_compared excess_groups warnings header_problems
expect_rc 2 "missing file exits 2" -- "$CLI" compare "$TMP/nope.csv" "$REF"

# The drag file: inputs phi, Re (and the exact column branch) per failing row, relative error,
# tolerance. A 1 % slope error in F3 (column F3 scaled on every row) fails F3 with rel 0.01.
DRAG="$SRC/reference-data/drag-bso.csv"
python3 - "$DRAG" "$TMP/f3.csv" <<'PY'
import csv, sys
rows = list(csv.reader(l for l in open(sys.argv[1]) if not l.startswith("#")))
h = rows[0]; k = h.index("F3")
with open(sys.argv[2], "w") as f:
    f.write(",".join(h) + "\n")
    for r in rows[1:]:
        r[k] = repr(float(r[k]) * 1.01)
        f.write(",".join(r) + "\n")
PY
expect_rc 1 "a 1 % F3 error fails" -- "$CLI" compare "$TMP/f3.csv" "$DRAG" --worst 3
expect_fgrep "$TMP/out" "inputs of row" "a failing row prints its inputs"
expect_grep "$TMP/out" "inputs of row [0-9]*: phi=[0-9.e-]*, Re=[0-9.e]*, branch=" "the inputs are phi, Re and branch"
expect_grep "$TMP/out" "column F3: .*rel 0\.01 > allowed [0-9.e-]* (rel_tol 1e-12, abs_tol 0)" "relative error and tolerance printed"
# F3 does not depend on Re: the 9 rows of one phi fail identically and are one group.
expect_grep "$TMP/out" "^  9 rows ([0-9, ]*) column F3: " "identical failures grouped with a count"
expect_grep "$TMP/out" "171 out of tolerance, 19 distinct" "excess and distinct counts"
expect_rc 1 "a 1 % F3 error fails (--json)" -- "$CLI" compare "$TMP/f3.csv" "$DRAG" --json --worst 100
checks=$((checks + 1))
if ! python3 - "$TMP/out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
e = d["excesses"][0]
assert set(e["inputs"]) == {"phi", "Re", "branch"}, e["inputs"]
assert abs(e["rel_error"] - 0.01) < 1e-9 and e["rel_tol"] == 1e-12 and e["abs_tol"] == 0, e
assert abs(e["allowed"] - 1e-12 * abs(float(e["reference"]))) <= 1e-25, e
assert d["excess_group_count"] == 19 and len(d["excess_groups"]) == 19, d["excess_group_count"]
assert all(g["count"] == 9 and len(g["rows"]) == 9 for g in d["excess_groups"]), [g["count"] for g in d["excess_groups"]]
assert d["columns_compared"] == 10 and d["columns_missing"] == [] and d["input_columns"] == ["phi", "Re", "branch"], d
assert d["reference_has_tolerances"] and d["warnings"] == [] and d["header_problems"] == []
PY
then echo "FAIL: --json failing-cell fields (inputs, rel_error, rel_tol, groups, column counts)"; fails=$((fails + 1)); fi

# A missing column is not counted as compared: 9 of the 10.
cut -d, -f1-9 "$TMP/f3.csv" >"$TMP/no_re_t.csv"
python3 - "$DRAG" "$TMP/no_re_t.csv" <<'PY'
import csv, sys
rows = list(csv.reader(l for l in open(sys.argv[1]) if not l.startswith("#")))
open(sys.argv[2], "w").write("\n".join(",".join(r[:9]) for r in rows) + "\n")
PY
expect_rc 1 "a missing column fails" -- "$CLI" compare "$TMP/no_re_t.csv" "$DRAG"
expect_fgrep "$TMP/out" "compared 1539 cells in 9 columns (1 of the reference's 10 missing)" "exact column count"
expect_fgrep "$TMP/out" "candidate lacks column 'Re_transition'" "the missing column named"

# Swapped arguments: the "reference" (a candidate without # column lines) declares no tolerances.
expect_rc 1 "swapped arguments fail" -- "$CLI" compare "$DRAG" "$TMP/f3.csv"
expect_fgrep "$TMP/out" "warning: the reference $TMP/f3.csv declares no tolerances" "no-tolerance warning"
expect_fgrep "$TMP/out" "the arguments are likely swapped" "swapped-arguments hint"
expect_rc 0 "the unswapped order passes the unperturbed copy" -- "$CLI" compare "$DRAG" "$DRAG"
expect_rc 1 "swapped arguments (--json)" -- "$CLI" compare "$DRAG" "$TMP/f3.csv" --json
checks=$((checks + 1))
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert not d["reference_has_tolerances"] and "swapped" in d["warnings"][0]' "$TMP/out" ||
  { echo "FAIL: --json swapped-arguments warning"; fails=$((fails + 1)); }

# Header problems, each explained with a hint: quoted names, ';' and tab separators, BOM, CRLF.
grep -v '^#' "$REF" >"$TMP/plain.csv"
sed '1s/\([a-z_]*\)/"\1"/g' "$TMP/plain.csv" >"$TMP/quoted.csv"
expect_rc 1 "quoted header fails" -- "$CLI" compare "$TMP/quoted.csv" "$REF"
expect_fgrep "$TMP/out" "has quoted column names" "quoted header explained"
expect_fgrep "$TMP/out" "hint: write the names bare" "quoted header hint"
tr ',' ';' <"$TMP/plain.csv" >"$TMP/semicolon.csv"
"$CLI" compare "$TMP/semicolon.csv" "$REF" >"$TMP/out" 2>&1
expect_fgrep "$TMP/out" "separates its header with ';'" "semicolon separator explained"
expect_fgrep "$TMP/out" "hint: separate the columns with ','" "semicolon hint"
tr ',' '\t' <"$TMP/plain.csv" >"$TMP/tab.csv"
"$CLI" compare "$TMP/tab.csv" "$REF" >"$TMP/out" 2>&1
expect_fgrep "$TMP/out" "separates its header with tabs" "tab separator explained"
printf '\357\273\277' | cat - "$TMP/plain.csv" >"$TMP/bom.csv"
"$CLI" compare "$TMP/bom.csv" "$REF" >"$TMP/out" 2>&1
expect_fgrep "$TMP/out" "starts with a UTF-8 byte-order mark" "BOM explained"
sed 's/$/\r/' "$TMP/plain.csv" >"$TMP/crlf.csv"
"$CLI" compare "$TMP/crlf.csv" "$REF" >"$TMP/out" 2>&1
expect_fgrep "$TMP/out" "has Windows line ends (CRLF)" "CRLF explained"
"$CLI" compare "$TMP/quoted.csv" "$REF" --json >"$TMP/out" 2>&1
checks=$((checks + 1))
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert "quoted" in d["header_problems"][0]["problem"] and d["header_problems"][0]["hint"]' "$TMP/out" ||
  { echo "FAIL: --json header_problems"; fails=$((fails + 1)); }
finish
