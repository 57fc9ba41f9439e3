# Helpers for CLI contract tests: each script is run by CTest as `bash script CLI SRCDIR`.
set -u
CLI=$1
SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
checks=0
# A helper called with the wrong arguments is a broken test, not a passing one: it says so and fails.
misuse() {
  echo "FAIL: test script misuse: $*"; fails=$((fails + 1)); checks=$((checks + 1))
}
# expect_rc RC DESCRIPTION -- command...   (stdout -> $TMP/out, stderr -> $TMP/err)
expect_rc() {
  if [ $# -lt 4 ] || [ "$3" != "--" ]; then misuse "expect_rc RC DESCRIPTION -- command... (got: $*)"; return 1; fi
  local want=$1 what=$2
  shift 3
  checks=$((checks + 1))
  "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL: $what: exit $rc, expected $want"; sed 's/^/  stderr: /' "$TMP/err" | head -5; fails=$((fails + 1))
    return 1
  fi
  return 0
}
# expect_grep FILE PATTERN DESCRIPTION
expect_grep() {
  if [ $# -ne 3 ] || [ "$2" = "--" ]; then misuse "expect_grep FILE PATTERN DESCRIPTION (got: $*)"; return; fi
  checks=$((checks + 1))
  if ! grep -q -- "$2" "$1"; then
    echo "FAIL: $3: '$2' not found in $(basename "$1")"; head -5 "$1" | sed 's/^/  /'; fails=$((fails + 1))
  fi
}
# expect_fgrep FILE TEXT DESCRIPTION : like expect_grep, TEXT a fixed string (brackets, dots literal)
expect_fgrep() {
  if [ $# -ne 3 ] || [ "$2" = "--" ]; then misuse "expect_fgrep FILE TEXT DESCRIPTION (got: $*)"; return; fi
  checks=$((checks + 1))
  if ! grep -q -F -- "$2" "$1"; then
    echo "FAIL: $3: '$2' not found in $(basename "$1")"; head -5 "$1" | sed 's/^/  /'; fails=$((fails + 1))
  fi
}
# expect_option FILE OPTION DESCRIPTION : FILE (a --help text) names OPTION as a whole word:
# --out does not match --out-dir or --output, --json does not match --jsonl.
expect_option() {
  if [ $# -ne 3 ] || [ "${2#--}" = "$2" ]; then misuse "expect_option FILE --OPTION DESCRIPTION (got: $*)"; return; fi
  checks=$((checks + 1))
  if ! grep -q -E -- "(^|[^-[:alnum:]_])$2([^-[:alnum:]_]|\$)" "$1"; then
    echo "FAIL: $3: option $2 not named in $(basename "$1")"; fails=$((fails + 1))
  fi
}
# expect_absent PATH DESCRIPTION : PATH does not exist (a refused run wrote nothing)
expect_absent() {
  if [ $# -ne 2 ] || [ -z "$1" ]; then misuse "expect_absent PATH DESCRIPTION (got: $*)"; return; fi
  checks=$((checks + 1))
  if [ -e "$1" ]; then echo "FAIL: $2: $1 exists"; fails=$((fails + 1)); rm -rf "$1"; fi
}
# expect_json_keys FILE KEY... : the file is one JSON object holding every KEY (top level)
expect_json_keys() {
  local f=$1; shift
  checks=$((checks + 1))
  if ! python3 - "$f" "$@" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
missing = [k for k in sys.argv[2:] if k not in d]
if missing:
    print("missing keys:", missing); sys.exit(1)
PY
  then echo "FAIL: JSON keys in $(basename "$f")"; fails=$((fails + 1)); fi
}
finish() {
  echo "$((checks - fails)) passed, $fails failed"
  [ "$fails" -eq 0 ]
}
