# `cohbench compare` passes the unperturbed reference and catches a perturbed copy.
. "$(dirname "$0")/lib.sh"
REF="$SRC/reference-data/scene-derived.csv"
expect_rc 0 "compare reference with itself" -- "$CLI" compare "$REF" "$REF"
expect_grep "$TMP/out" "PASS" "prints PASS"
# Perturb the 'value' of the first data row by 1e-6 relative (tolerance 1e-12).
awk -F, 'BEGIN{OFS=","} /^#/ {print; next} !h {print; h=1; next} !d {$2 = $2 * (1 + 1e-6); d=1} {print}' "$REF" >"$TMP/perturbed.csv"
expect_rc 1 "perturbed copy fails" -- "$CLI" compare "$TMP/perturbed.csv" "$REF"
expect_grep "$TMP/out" "row 1 column value" "worst row printed"
expect_rc 1 "perturbed copy fails (--json)" -- "$CLI" compare "$TMP/perturbed.csv" "$REF" --json
expect_json_keys "$TMP/out" passed excesses worst_per_column
expect_rc 2 "missing file exits 2" -- "$CLI" compare "$TMP/nope.csv" "$REF"
finish
