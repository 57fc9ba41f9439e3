# CTest (label "reference"): regenerate one reference-data file into the build tree and compare it
# with the committed copy, with the committed copy's per-column tolerances.
#   bash regenerate_compare.sh CLI SRCDIR NAME OUTDIR [--all]
set -u
cli=$1 src=$2 name=$3 out=$4
shift 4
ref="$src/reference-data/$name.csv"
if [ ! -f "$ref" ]; then
  echo "FAIL: $ref is not committed (generate it: cohbench reference regenerate --only '^$name\$' $*)"
  exit 1
fi
mkdir -p "$out" || exit 1
"$cli" reference regenerate --only "^$name\$" --out "$out" "$@" || { echo "FAIL: regenerating $name"; exit 1; }
"$cli" compare "$out/$name.csv" "$ref"
