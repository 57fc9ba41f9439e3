#!/usr/bin/env bash
# Mutation check: does the verification suite catch a deliberate 2 % error in the physics?
#
#   scripts/mutation-check.sh [BUILD_DIR] [MUTATION...]
#
# BUILD_DIR is a configured, built release tree (default build/release); MUTATION names a patch in
# benchmarks/mutation/ without .patch (default: all of them). For each mutation the script
#   1. copies the tracked sources and a snapshot of BUILD_DIR into a work folder (the checkout and
#      its build are never modified, and the product code holds no mutation hooks),
#   2. applies the patch to the copy, recompiles that one translation unit with the exact command
#      ninja uses for it, re-archives libcohbench.a and relinks cohbench,
#   3. runs `nice cohbench verify --quick --jobs N --no-plots --json` over the whole suite (or the
#      cases matching $MUTATION_FILTER),
#   4. restores the pristine object file, and records which cases failed.
# A baseline run of the unmutated snapshot comes first; a mutation is "caught" by a case that
# passes in the baseline and fails (or throws) with the mutation.
#
# Environment: MUTATION_WORK (work folder, default a new mktemp -d; kept, results in it),
# MUTATION_JOBS (verify --jobs, default 2), MUTATION_FILTER (verify --filter, default all cases),
# MUTATION_OUT (markdown table written after every run, default $MUTATION_WORK/mutation-table.md),
# MUTATION_REUSE_BASELINE (set: keep an earlier baseline.json in the same work folder).
# The table lists, per mutation, the cases that caught it, and a case-by-mutation matrix.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build/release}" && pwd)
shift || true
MUTS=("$@")
if [ ${#MUTS[@]} -eq 0 ]; then
  for p in "$ROOT"/benchmarks/mutation/*.patch; do MUTS+=("$(basename "$p" .patch)"); done
fi
WORK=${MUTATION_WORK:-$(mktemp -d)}
JOBS=${MUTATION_JOBS:-2}
FILTER=${MUTATION_FILTER:-.*}
OUTMD=${MUTATION_OUT:-$WORK/mutation-table.md}
[ -x "$BUILD/cohbench" ] || { echo "mutation-check: $BUILD/cohbench not built" >&2; exit 2; }
mkdir -p "$WORK/results"
TREE=$WORK/tree
SNAP=$TREE/build/release

echo "mutation-check: snapshot of $BUILD into $TREE"
rm -rf "$TREE"
mkdir -p "$TREE/build"
(cd "$ROOT" && git ls-files -z | tar --null -T - -cf -) | tar -C "$TREE" -xf -
cp -a "$BUILD" "$SNAP"
# The commands ninja runs for cohbench (compile, archive and link run in the build folder, with
# paths relative to it, so they run unchanged in the snapshot).
ninja -C "$SNAP" -t commands cohbench >"$WORK/commands.txt"
# The source folder BUILD was configured from: a compile command names it when the build used
# absolute paths (-I/SRC/src, -c /SRC/src/x.cpp); those are moved to the copy.
SRCDIR=$(sed -n 's#^CMAKE_HOME_DIRECTORY:INTERNAL=##p' "$SNAP/CMakeCache.txt")
AR_CMD=$(grep -F '/usr/bin/ar qc libcohbench.a' "$WORK/commands.txt" | tail -1)
LINK_CMD=$(grep -F -- '-o cohbench ' "$WORK/commands.txt" | tail -1)
[ -n "$AR_CMD" ] && [ -n "$LINK_CMD" ] || { echo "mutation-check: archive/link commands not found" >&2; exit 3; }

relink() { (cd "$SNAP" && eval "$AR_CMD" && eval "$LINK_CMD"); }

run_suite() {  # NAME
  local name=$1 rc=0
  echo "mutation-check: $name: verify --quick (jobs $JOBS) at $(date -u +%H:%M:%S)"
  (cd "$SNAP" && nice -n 10 ./cohbench verify --quick --jobs "$JOBS" --no-plots --json --filter "$FILTER" \
      --out "$WORK/out/$name") >"$WORK/results/$name.json" 2>"$WORK/results/$name.err" || rc=$?
  echo "mutation-check: $name: exit $rc at $(date -u +%H:%M:%S)"
}

table() {
  python3 - "$WORK/results" "$FILTER" "$JOBS" "${MUTS[@]}" >"$OUTMD" <<'PY'
import json, os, sys
res, filt, jobs, muts = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def load(name):
    p = os.path.join(res, name + ".json")
    if not os.path.exists(p) or os.path.getsize(p) == 0: return None
    try: d = json.load(open(p))
    except Exception: return None
    return {c["id"]: c["passed"] for c in d["results"]}
base = load("baseline")
if base is None: sys.exit(0)
done = [(m, load(m)) for m in muts]
done = [(m, r) for m, r in done if r is not None]
print("Baseline: %d of %d cases pass at --quick%s." % (sum(base.values()), len(base),
      "" if all(base.values()) else " (failing: " + ", ".join(k for k, v in base.items() if not v) + ")"))
print("\n| mutation (+2 %) | cases caught | caught by |\n|---|---|---|")
for m, r in done:
    caught = [k for k in sorted(base) if base[k] and r.get(k) is False]
    print("| %s | %d | %s |" % (m, len(caught), ", ".join(caught) if caught else "**none**"))
print("\n| case | " + " | ".join(m for m, _ in done) + " |\n|---|" + "---|" * len(done))
for k in sorted(base):
    cells = []
    for m, r in done:
        if not base[k]: cells.append("fails in baseline")
        else: cells.append("**caught**" if r.get(k) is False else "-")
    print("| %s | %s |" % (k, " | ".join(cells)))
PY
}

if [ -n "${MUTATION_REUSE_BASELINE:-}" ] && [ -s "$WORK/results/baseline.json" ]; then
  echo "mutation-check: baseline: reusing $WORK/results/baseline.json"
else
  run_suite baseline
fi
table
for m in "${MUTS[@]}"; do
  patchfile=$ROOT/benchmarks/mutation/$m.patch
  [ -f "$patchfile" ] || { echo "mutation-check: no $patchfile" >&2; exit 2; }
  src=$(sed -n 's#^+++ b/\([^[:space:]]*\).*#\1#p' "$patchfile" | head -1)
  obj=CMakeFiles/cohbench_lib.dir/$src.o
  compile=$(grep -E -- "-c (\.\./\.\./|$SRCDIR/)$src( |\$)" "$WORK/commands.txt" | tail -1 | sed "s#$SRCDIR/src#$TREE/src#g")
  [ -n "$compile" ] || { echo "mutation-check: no compile command for $src" >&2; exit 3; }
  cp "$SNAP/$obj" "$WORK/pristine.o"
  (cd "$TREE" && patch -s -p1 <"$patchfile")
  echo "mutation-check: $m: compiling $src"
  (cd "$SNAP" && eval "$compile") && relink
  run_suite "$m"
  (cd "$TREE" && patch -s -R -p1 <"$patchfile")
  cp "$WORK/pristine.o" "$SNAP/$obj"
  relink
  table
done
echo "mutation-check: table in $OUTMD"
cat "$OUTMD"
