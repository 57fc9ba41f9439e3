#!/usr/bin/env bash
# CLI contract of `cohbench extract`: shear --quick x 2 replicates -> extract --json with exactly the
# contract keys; table with the contract columns and provenance; bad input exits 2 naming the problem.
# Args: $1 = cohbench executable, $2 = source dir.
set -euo pipefail
CLI="$1"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
for k in 0 1; do "$CLI" shear --quick --replicate "$k" --out "$TMP/runs/r$k" --json > /dev/null; done
"$CLI" extract "$TMP/runs" --out "$TMP/ext" --quick --no-plot --json > "$TMP/out.json"
python3 - "$TMP/out.json" "$TMP/ext/continuum_inputs.csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["pairs", "granular_temperature_m2_s2", "singlet_only_breakage_fraction"]:
    assert k in j, k
assert len(j["pairs"]) == 15, len(j["pairs"])
# runs of this build record per-interval daughters and exchanges
assert j["daughters_scope"] == "all intervals", j["daughters_scope"]
for k in ["exchange_breakage_fraction", "singlet_only_fraction_without_exchanges"]:
    assert k in j and k + "_ci" in j, k
# the impact-speed comparison with Eq. 26 and Figure 3 in the paper's layout
imp = j["impact_speed_11"]
assert len(imp) == 2 and sorted(x["shear_rate_1_s"] for x in imp) == [75.0, 200.0], imp
for x in imp:
    assert x["collisions"] > 0 and x["eq26_mean_m_s"] > 0 and 0.5 < x["mean_ratio"] < 2, x
files = " ".join(j["files"])
assert "figure3_paper.gp" in files and "impact_speeds.csv" in files, files
for p in j["pairs"]:
    for k in ["i", "j", "v_a_crit_m_s", "v_a_ci", "v_b_crit_m_s", "v_b_ci", "d_coll_m", "d_ci",
              "collisions", "agglomerations", "breakages", "censored"]:
        assert k in p, k
    assert len(p["v_a_ci"]) == 2 and len(p["d_ci"]) == 2
    assert p["i"] <= p["j"]
    # never a silent 0: a zero-count cell carries a reason
    if p["collisions"] == 0:
        assert "no_collisions" in p["censored"], p
    if p["collisions"] > 0 and p["agglomerations"] == 0:
        assert "no_agglomeration" in p["censored"], p
lines = open(sys.argv[2]).read().splitlines()
meta = [l for l in lines if l.startswith("#")]
assert any(l.startswith("# commit:") for l in meta) and any(l.startswith("# generator:") for l in meta)
header = [l for l in lines if not l.startswith("#")][0].split(",")
for c in ["i", "j", "v_a_crit_m_s", "v_b_crit_m_s", "d_coll_m"]:
    assert c in header, c
PY
# bad input: a folder without stats.json -> exit 2 and a message naming it
set +e
"$CLI" extract "$TMP/nothing_here" --out "$TMP/x" 2> "$TMP/err.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "expected exit 2, got $rc"; exit 1; }
grep -q -F "RUN_DIR '$TMP/nothing_here': no such file or folder" "$TMP/err.txt" || { echo "message does not name the folder:"; cat "$TMP/err.txt"; exit 1; }
[ ! -e "$TMP/x" ] || { echo "a refused extract wrote $TMP/x"; exit 1; }
# the same replicate twice -> exit 2
set +e
"$CLI" extract "$TMP/runs/r0" "$TMP/runs/r0" --out "$TMP/x" 2> "$TMP/err2.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "expected exit 2 for a duplicated replicate, got $rc"; exit 1; }
grep -q -F "given twice: the same replicate would be counted twice" "$TMP/err2.txt" || { echo "duplicate message wrong:"; cat "$TMP/err2.txt"; exit 1; }
[ ! -e "$TMP/x" ] || { echo "a refused extract (duplicate replicate) wrote $TMP/x"; exit 1; }
echo "extract CLI contract: OK"
