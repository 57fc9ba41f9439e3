# Bad numeric input on every command: exit 2, a message naming the option, the
# value and the allowed range (the scene key's range where the option sets a key), and nothing
# written into --out. One check per bad value.
. "$(dirname "$0")/lib.sh"
NONE="$TMP/not-created"   # given as --out DIR to refused runs: must never appear
# Every refused call runs in an empty working directory that must stay empty, so that a command
# without an --out option (eval, compare) is also checked to write nothing.
case $CLI in /*) ;; *) CLI=$PWD/$CLI ;; esac
case $SRC in /*) ;; *) SRC=$PWD/$SRC ;; esac
CWD="$TMP/cwd"
mkdir -p "$CWD"
# bad DESCRIPTION TEXT -- command... : exit 2, stderr holds TEXT (fixed string), nothing on stdout,
# $NONE not created, the working directory still empty
bad() {
  local what=$1 text=$2
  shift 2
  pushd "$CWD" >/dev/null || exit 1
  expect_rc 2 "$what" "$@"
  popd >/dev/null || exit 1
  expect_fgrep "$TMP/err" "$text" "$what: message"
  expect_absent "$NONE" "$what: no output directory"
  checks=$((checks + 1))
  if [ -s "$TMP/out" ]; then echo "FAIL: $what: printed a result"; head -3 "$TMP/out" | sed 's/^/  /'; fails=$((fails + 1)); fi
  checks=$((checks + 1))
  if [ -n "$(ls -A "$CWD")" ]; then
    echo "FAIL: $what: wrote into the working directory: $(ls -A "$CWD")"; fails=$((fails + 1)); rm -rf "${CWD:?}"/* "$CWD"/.[!.]*
  fi
}
# shear: every case also passes --quick, so that a regression costs seconds, not hours.
shear_q() { "$CLI" shear --quick --out "$NONE" "$@"; }
bad "shear --oscillations -1" "--oscillations = -1: must be in [1, inf)" -- shear_q --oscillations -1
bad "shear --oscillations 0" "--oscillations = 0: must be in [1, inf)" -- shear_q --oscillations 0
bad "shear --oscillations 1.5" "'--oscillations'" -- shear_q --oscillations 1.5
bad "shear --rate -5 --duration 1" "--rate = -5: must be in [0, inf) 1/s" -- shear_q --rate -5 --duration 1
bad "shear --rate nan" "--rate = nan: must be in [0, inf) 1/s" -- shear_q --rate nan --duration 1
bad "shear --rate inf" "--rate = inf: must be in [0, inf) 1/s" -- shear_q --rate inf --duration 1
bad "shear --rate abc" "'--rate'" -- shear_q --rate abc --duration 1
bad "shear --duration 0" "--duration = 0: must be in (0, inf) s" -- shear_q --rate 75 --duration 0
bad "shear --duration -1" "--duration = -1: must be in (0, inf) s" -- shear_q --rate 75 --duration -1
bad "shear --duration inf" "--duration = inf: must be in (0, inf) s" -- shear_q --rate 75 --duration inf
bad "shear --duration without --rate" "--rate and --duration go together" -- shear_q --duration 1
bad "shear --snapshots -0.001" "--snapshots = -0.001: must be in [0, inf) s" -- shear_q --snapshots -0.001
bad "shear --snapshots nan" "--snapshots = nan: must be in [0, inf) s" -- shear_q --snapshots nan
bad "shear --replicate -1" "--replicate = -1: must be in [0, inf)" -- shear_q --replicate -1
bad "shear --seed -1" "--seed = -1: must be an integer in [0, 18446744073709551615]" -- shear_q --seed -1
bad "shear --seed 1.5" "--seed = 1.5: must be an integer" -- shear_q --seed 1.5
bad "shear --seed 2^64" "--seed = 18446744073709551616: must be an integer" -- shear_q --seed 18446744073709551616
# ... while the largest seed still runs and is recorded as given
expect_rc 0 "shear --seed 2^64-1 accepted" -- "$CLI" shear --quick --out "$TMP/maxseed" --seed 18446744073709551615
expect_fgrep "$TMP/maxseed/stats.json" '"seed": 18446744073709551615' "the largest seed reaches stats.json"
bad "shear --threads -1" "--threads = -1: must be in [0, inf)" -- shear_q --threads -1
bad "shear --stop-after-steps -1" "--stop-after-steps = -1: must be in [0, inf)" -- shear_q --stop-after-steps -1
bad "shear --protocol negative rate" "--protocol step 2 RATE = -200: must be in [0, inf) 1/s" -- shear_q --protocol 75:1,-200:1
bad "shear --protocol zero seconds" "--protocol step 1 SECONDS = 0: must be in (0, inf) s" -- shear_q --protocol 75:0
bad "shear --protocol nan seconds" "--protocol step 1 SECONDS = nan: must be in (0, inf) s" -- shear_q --protocol 75:nan
bad "shear --protocol empty" "--protocol: at least one RATE:SECONDS step" -- shear_q --protocol ""
bad "shear --cohesion empty" "--cohesion = : must be on or off" -- shear_q --cohesion ""
bad "shear --set shear.oscillations=0" "scene key shear.oscillations = 0" -- shear_q --set shear.oscillations=0
bad "shear dt refused by the plan" "dem.steps_per_contact_time" -- shear_q --set dem.steps_per_contact_time=2
bad "shear --resume with --oscillations" "do not give --oscillations" -- "$CLI" shear --resume "$NONE" --oscillations 2
bad "shear --resume with --seed" "do not give --seed" -- "$CLI" shear --resume "$NONE" --seed 3
bad "shear --resume empty" "--resume = (empty)" -- "$CLI" shear --resume ""
# collide
bad "collide --v 0" "--v = 0: must be in (0, inf) m/s" -- "$CLI" collide --v 0 --out "$NONE"
bad "collide --v nan" "--v = nan: must be in (0, inf) m/s" -- "$CLI" collide --v nan --out "$NONE"
bad "collide --v abc" "'--v'" -- "$CLI" collide --v abc --out "$NONE"
bad "collide --steps-per-tc 3" "--steps-per-tc = 3: must be in [4, inf)" -- "$CLI" collide --steps-per-tc 3 --out "$NONE"
bad "collide --rel-tol 0" "--rel-tol = 0: must be in [1e-14, 0.01]" -- "$CLI" collide --rel-tol 0 --out "$NONE"
bad "collide --vcrit-tol 0.5" "--vcrit-tol = 0.5: must be in [1e-12, 0.1]" -- "$CLI" collide --find-vcrit --vcrit-tol 0.5 --out "$NONE"
bad "collide --points 1" "--points = 1: must be in [2, 10000]" -- "$CLI" collide --sweep --points 1 --out "$NONE"
# extract
bad "extract --seed -1" "--seed = -1: must be an integer" -- "$CLI" extract "$TMP" --out "$NONE" --seed -1
bad "extract bootstrap resamples -1" "extraction.bootstrap_resamples = -1" -- \
  "$CLI" extract "$TMP" --out "$NONE" --set extraction.bootstrap_resamples=-1
bad "extract confidence level 1" "extraction.confidence_level = 1" -- \
  "$CLI" extract "$TMP" --out "$NONE" --set extraction.confidence_level=1
# riser-continuum
IN="$SRC/reference-data/sample-continuum-inputs.csv"
bad "riser-continuum --eps-s 0" "--eps-s = 0: must be in (0, 0.64)" -- "$CLI" riser-continuum --inputs "$IN" --eps-s 0 --out "$NONE"
bad "riser-continuum --eps-s 0.64" "--eps-s = 0.64: must be in (0, 0.64)" -- "$CLI" riser-continuum --inputs "$IN" --eps-s 0.64 --out "$NONE"
bad "riser-continuum --eps-s -0.01" "--eps-s = -0.01: must be in (0, 0.64)" -- "$CLI" riser-continuum --inputs "$IN" --eps-s -0.01 --out "$NONE"
bad "riser-continuum --eps-s nan" "--eps-s = nan: must be in (0, 0.64)" -- "$CLI" riser-continuum --inputs "$IN" --eps-s nan --out "$NONE"
# verify
bad "verify --jobs 0" "--jobs = 0: must be in [1, 256]" -- "$CLI" verify --quick --jobs 0 --out "$NONE"
bad "verify --jobs 257" "--jobs = 257: must be in [1, 256]" -- "$CLI" verify --quick --jobs 257 --out "$NONE"
bad "verify --seed -1" "--seed = -1: must be an integer" -- "$CLI" verify --quick --seed -1 --out "$NONE"
# compare
REF="$SRC/reference-data/scene-derived.csv"
bad "compare --worst -1" "--worst = -1: must be in [0, inf)" -- "$CLI" compare "$REF" "$REF" --worst -1
# eval models
bad "eval capillary --D nan" "--D = nan" -- "$CLI" eval capillary --D nan
bad "eval hertz --overlap nan" "--overlap = nan" -- "$CLI" eval hertz --overlap nan
bad "eval hertz --rate inf" "--rate = inf" -- "$CLI" eval hertz --overlap 5e-8 --rate inf
bad "eval hertz --impact-speed 0" "--impact-speed = 0: must be in (0, inf) m/s" -- "$CLI" eval hertz --overlap 5e-8 --impact-speed 0
bad "eval drag --phi 1" "--phi = 1: must be in [0, 1)" -- "$CLI" eval drag --phi 1 --re 1
bad "eval drag --phi nan" "--phi = nan: must be in [0, 1)" -- "$CLI" eval drag --phi nan --re 1
bad "eval drag --re -1" "--re = -1: must be in [0, inf)" -- "$CLI" eval drag --phi 0.1 --re -1
bad "eval drag --eps-i > --phi" "--eps-i = 0.2: must be in [0, 0.1]" -- "$CLI" eval drag --phi 0.1 --eps-i 0.2 --d 64e-6 --slip 0.5
bad "eval drag --d 0" "--d = 0: must be in (0, inf) m" -- "$CLI" eval drag --phi 0.1 --eps-i 0.05 --d 0 --slip 0.5
bad "eval drag --slip nan" "--slip = nan: must be in (-inf, inf) m/s" -- "$CLI" eval drag --phi 0.1 --eps-i 0.05 --d 64e-6 --slip nan
bad "eval success --v-crit -1" "--v-crit = -1: must be in [0, inf) m/s" -- "$CLI" eval success --v-crit -1 --theta-i 1e-4 --theta-j 1e-4
bad "eval success --theta-i -1" "--theta-i = -1: must be in [0, inf) m^2/s^2" -- "$CLI" eval success --v-crit 0.05 --theta-i -1 --theta-j 1e-4
bad "eval success --theta-j nan" "--theta-j = nan: must be in [0, inf) m^2/s^2" -- "$CLI" eval success --v-crit 0.05 --theta-i 1e-4 --theta-j nan
bad "eval success --dof-i 0" "--dof-i = 0: must be in (0, inf)" -- "$CLI" eval success --v-crit 0.05 --theta-i 1e-4 --theta-j 1e-4 --dof-i 0
bad "eval eeff --e-int 1.5" "--e-int = 1.5: must be in [0, 1]" -- "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 1.5
bad "eval eeff --dof-j -3" "--dof-j = -3: must be in (0, inf)" -- "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 0.9 --dof-j -3
bad "eval eeff --v-crit-11 -1" "--v-crit-11 = -1: must be in [0, inf) m/s" -- \
  "$CLI" eval eeff --v-crit 0.02 --theta-i 1e-4 --theta-j 1e-4 --e-int 0.9 --set closures.eeff_lower_limit=singlet --v-crit-11 -1
CF="--theta-i 1e-4 --theta-j 1e-4"
bad "eval collision-frequency --n-i -1" "--n-i = -1: must be in [0, inf) 1/m^3" -- "$CLI" eval collision-frequency --n-i -1 --n-j 1e12 --d-ij 64e-6 --g0 1.2 $CF
bad "eval collision-frequency --d-ij -1" "--d-ij = -1: must be in [0, inf) m" -- "$CLI" eval collision-frequency --n-i 1e12 --n-j 1e12 --d-ij -1 --g0 1.2 $CF
bad "eval collision-frequency --g0 0" "--g0 = 0: must be in (0, inf)" -- "$CLI" eval collision-frequency --n-i 1e12 --n-j 1e12 --d-ij 64e-6 --g0 0 $CF
IA="--rho 2500 --eps 0.005 --T 1e-14 --e-int 0.9"
bad "eval ia --d 0" "--d = 0: must be in (0, inf) m" -- "$CLI" eval ia --d 0 $IA
bad "eval ia --rho -1" "--rho = -1: must be in (0, inf) kg/m^3" -- "$CLI" eval ia --d 64e-6 --rho -1 --eps 0.005 --T 1e-14 --e-int 0.9
bad "eval ia --eps 1" "--eps = 1: must be in [0, 1)" -- "$CLI" eval ia --d 64e-6 --rho 2500 --eps 1 --T 1e-14 --e-int 0.9
bad "eval ia --T nan" "--T = nan: must be in (0, inf) J" -- "$CLI" eval ia --d 64e-6 --rho 2500 --eps 0.005 --T nan --e-int 0.9
bad "eval ia --e-int 2" "--e-int = 2: must be in [0, 1]" -- "$CLI" eval ia --d 64e-6 --rho 2500 --eps 0.005 --T 1e-14 --e-int 2
# the common options: an empty --out or --scene is refused, not read as "not given"
bad "riser-continuum --out empty" "--out = (empty): must name a directory" -- "$CLI" riser-continuum --inputs "$IN" --eps-s 0.01 --out ""
bad "collide --scene empty" "--scene = (empty): must name a TOML file" -- "$CLI" collide --scene "" --out "$NONE"
finish
