# CLI conventions of the foundation issue: help on every level, exit codes, scene errors.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "top-level --help" -- "$CLI" --help
expect_grep "$TMP/out" "verify" "--help lists verify"
expect_rc 2 "unknown command exits 2" -- "$CLI" verfy
expect_grep "$TMP/err" "did you mean 'verify'" "unknown command hints"
expect_rc 0 "verify --help" -- "$CLI" verify --help
expect_rc 2 "unknown option exits 2" -- "$CLI" verify --quik
expect_grep "$TMP/err" "quik" "unknown option named"
expect_rc 0 "scene list" -- "$CLI" scene list
expect_grep "$TMP/out" "riser" "scene list names riser"
expect_rc 0 "scene show riser" -- "$CLI" scene show riser
expect_grep "$TMP/out" "viscosity = 1.8335e-05" "riser shows Table 3 viscosity"
expect_grep "$TMP/out" "target_gas_velocity = 0.515" "riser shows Table 3 gas velocity"
expect_grep "$TMP/out" "height = 0.014375" "riser shows Table 3 height"
expect_rc 2 "bad --set exits 2" -- "$CLI" scene show oscillating-shear --set particle.youngs_modulus=-1
expect_grep "$TMP/err" "particle.youngs_modulus = -1" "message names key and value"
expect_grep "$TMP/err" "(0, inf)" "message names the range"
expect_rc 2 "unknown key exits 2" -- "$CLI" scene show riser --set gas.viscosty=1
expect_grep "$TMP/err" "gas.viscosty" "unknown key named"
printf '[particle]\ndiameter = 1e-4\n\ndensity = = 2\n' >"$TMP/bad.toml"
expect_rc 2 "malformed TOML exits 2" -- "$CLI" scene show oscillating-shear --scene "$TMP/bad.toml"
expect_grep "$TMP/err" "line 4\|:4" "malformed TOML names line 4"
printf 'scene = "riser"\n[gas]\ndensity = 1.2\n' >"$TMP/ok.toml"
expect_rc 0 "scene file loads" -- "$CLI" scene show --scene "$TMP/ok.toml"
expect_grep "$TMP/out" "density = 1.2" "file value applied"
"$CLI" scene show riser --set riser.solids_fraction=0.015 >"$TMP/rt.toml"
expect_rc 0 "scene show output reloads" -- "$CLI" scene show --scene "$TMP/rt.toml" --json
expect_grep "$TMP/out" '"riser.solids_fraction": 0.015' "round trip keeps the override"
expect_rc 0 "eval --list" -- "$CLI" eval --list
expect_rc 2 "eval unknown model exits 2" -- "$CLI" eval nosuchmodel
expect_rc 0 "verify --list --json" -- "$CLI" verify --list --json
expect_json_keys "$TMP/out" cases
# every registered case declares where its reference comes from
checks=$((checks + 1))
if ! python3 - "$TMP/out" <<'PY'
import json, sys
cases = json.load(open(sys.argv[1]))["cases"]
allowed = {"analytic", "manufactured", "independent", "peer", "self-consistency"}
bad = [(c["id"], c.get("class")) for c in cases if c.get("class") not in allowed]
if not cases or bad:
    print("cases without a class:", bad or "no cases"); sys.exit(1)
PY
then echo "FAIL: verify --list --json: a case without a class"; fails=$((fails + 1)); fi
expect_rc 0 "verify --list" -- "$CLI" verify --list
expect_grep "$TMP/out" "^V-CON-001  *analytic  *undamped Hertz" "verify --list shows the class column"
checks=$((checks + 1))
if grep -q "unclassified" "$TMP/out"; then echo "FAIL: verify --list: unclassified cases"; fails=$((fails + 1)); fi
finish
