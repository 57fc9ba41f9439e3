#!/usr/bin/env bash
# Mistaken inputs that used to be accepted or to run without end: each is refused up front (exit 2
# naming the option the user typed and its range) or fails clearly (exit 3 naming the quantity),
# with nothing written; and the ./cohbench wrapper keeps the caller's working directory.
. "$(dirname "$0")/lib.sh"
CLI=$(cd "$(dirname "$CLI")" && pwd)/$(basename "$CLI")
SRC=$(cd "$SRC" && pwd)
IN="$SRC/reference-data/sample-continuum-inputs.csv"
# bad RC WHAT TEXT -- command... : exit RC, TEXT (fixed string) on stderr, nothing on stdout
bad() {
  local rc=$1 what=$2 text=$3
  shift 4
  expect_rc "$rc" "$what" -- "$@"
  expect_fgrep "$TMP/err" "$text" "$what: names '$text'"
  checks=$((checks + 1))
  [ ! -s "$TMP/out" ] || { echo "FAIL: $what printed a result:"; head -3 "$TMP/out"; fails=$((fails + 1)); }
}

# eval: every form reads --scene/--set
bad 2 "eval drag --re --scene missing" "missing.toml" -- "$CLI" eval drag --phi 0.1 --re 1 --scene "$TMP/missing.toml"
bad 2 "eval drag --re --set particle.diameter=-1" "particle.diameter" -- "$CLI" eval drag --phi 0.1 --re 1 --set particle.diameter=-1
bad 2 "eval drag --re --set unknown key" "no.such_key" -- "$CLI" eval drag --phi 0.1 --re 1 --set no.such_key=1
expect_rc 0 "eval drag --re with a valid --set" -- "$CLI" eval drag --phi 0.1 --re 1 --set gas.density=1.2 --json
bad 2 "eval hertz --scene missing" "missing.toml" -- "$CLI" eval hertz --overlap 1e-9 --scene "$TMP/missing.toml"
bad 2 "eval capillary unknown key" "no.such_key" -- "$CLI" eval capillary --D 1e-7 --set no.such_key=1
# non-finite results are an error naming the quantity, never null
bad 3 "eval hertz overflow" "elastic_force_N" -- "$CLI" eval hertz --overlap 1e300 --rate 1e300 --json
expect_fgrep "$TMP/err" "not a finite number" "eval hertz overflow says why"
expect_rc 0 "eval drag F0/F1 null by design" -- "$CLI" eval drag --phi 0.005 --re 1 --json
expect_fgrep "$TMP/out" '"F0": null' "F0 stays null on the dilute branch (documented)"

# riser-dem: the message names --eps-s with the range its help states
bad 2 "riser-dem --eps-s 0.63" "--eps-s = 0.63: must be in (0, 0.35)" -- "$CLI" riser-dem --eps-s 0.63 --out "$TMP/none"
expect_absent "$TMP/none" "riser-dem --eps-s 0.63 wrote nothing"
expect_rc 0 "riser-dem --help" -- "$CLI" riser-dem --help
expect_fgrep "$TMP/out" "solids fraction in (0, 0.35)" "riser-dem's help states the range"
# --threads beyond the hardware is refused, naming the value and the range
HW=$(nproc)
bad 2 "riser-dem --threads 1000" "--threads = 1000: must be in [0, $HW]" -- "$CLI" riser-dem --eps-s 0.01 --threads 1000 --out "$TMP/none"
bad 2 "shear --threads 1000" "--threads = 1000: must be in [0, $HW]" -- "$CLI" shear --quick --threads 1000 --out "$TMP/none"
expect_absent "$TMP/none" "--threads 1000 wrote nothing"

# riser-continuum: outside the closures' validity refused up front; the transient is bounded
for e in 0.55 0.6 0.63; do
  bad 2 "riser-continuum --eps-s $e" "--eps-s = $e: must be in (0, 0.5]" -- \
    "$CLI" riser-continuum --inputs "$IN" --eps-s "$e" --out "$TMP/none"
done
bad 2 "riser-continuum sweep element 0.6" "riser.solids_fraction_sweep element = 0.6" -- \
  "$CLI" riser-continuum --inputs "$IN" --sweep --set 'riser.solids_fraction_sweep=[0.01, 0.6]' --out "$TMP/none"
expect_absent "$TMP/none" "refused riser-continuum runs wrote nothing"
bad 3 "riser-continuum transient step bound" "continuum.max_steps" -- \
  "$CLI" riser-continuum --inputs "$IN" --eps-s 0.0125 --solver transient --set continuum.max_steps=200 --out "$TMP/none"
bad 2 "continuum.max_steps 0" "continuum.max_steps" -- \
  "$CLI" riser-continuum --inputs "$IN" --eps-s 0.0125 --set continuum.max_steps=0

# reference regenerate --only that matches nothing
bad 2 "reference regenerate --only nothing" "--only = 'no-such-generator'" -- \
  "$CLI" reference regenerate --only no-such-generator --out "$TMP/none"
expect_absent "$TMP/none" "reference regenerate --only nothing wrote nothing"

# The wrapper runs the CLI in the caller's directory: a copy of it with its setup stubbed out.
mkdir -p "$TMP/w/scripts" "$TMP/w/build/release" "$TMP/elsewhere"
cp "$SRC/cohbench" "$TMP/w/cohbench"
printf 'cohbench_ensure_deps() { :; }\ncohbench_build() { :; }\n' > "$TMP/w/scripts/deps.sh"
ln -s "$CLI" "$TMP/w/build/release/cohbench"
cp "$IN" "$TMP/elsewhere/mine.csv"
checks=$((checks + 1))
if ! (cd "$TMP/elsewhere" && "../w/cohbench" riser-continuum --inputs mine.csv --eps-s 0.0125 --json >/dev/null 2>"$TMP/err"); then
  echo "FAIL: the wrapper lost the caller's directory:"; head -3 "$TMP/err"; fails=$((fails + 1))
fi
finish
