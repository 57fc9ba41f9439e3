#!/bin/sh
# The riser's process-level split on 2 cores: one `riser-dem` run alone
# against two at once (different replicates), REPEATS times at each eps_s; prints the throughput
# ratio 2 x wall(alone) / wall(slower of the pair) per repeat (2 = perfect, 1 = no gain).
# Usage: benchmarks/riser_process_split.sh BUILD/cohbench [OUTDIR]; env DURATION (default 0.004 s
# of simulated time from rest, Table 3 box), REPEATS (default 3). Run it on a quiet machine: any
# other load (a sweep, a build) lowers the ratio. Results: benchmarks/results/riser_dem.md.
set -eu
CLI=$1
OUT=${2:-/tmp/cohbench-riser-split}
DURATION=${DURATION:-0.004}
REPEATS=${REPEATS:-3}
mkdir -p "$OUT"
wall() {  # wall() REPLICATE EPS: runs one riser-dem, prints its wall_s
  d="$OUT/r$1-e$2"
  rm -rf "$d"
  "$CLI" riser-dem --eps-s "$2" --duration "$DURATION" --replicate "$1" --set riser.averaging_start=0 \
    --set riser.checkpoint_interval=1000 --out "$d" --json > "$d.json"
  python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['wall_s'])" "$d.json"
}
echo "eps_s,repeat,wall_alone_s,wall_pair_a_s,wall_pair_b_s,throughput_ratio"
for eps in 0.0075 0.02; do
  r=1
  while [ "$r" -le "$REPEATS" ]; do
    alone=$(wall 1 "$eps")
    wall 2 "$eps" > "$OUT/pa" &
    wall 3 "$eps" > "$OUT/pb" &
    wait
    python3 -c "import sys; a, p, q = map(float, sys.argv[4:7]); print('%s,%s,%.3f,%.3f,%.3f,%.3f' % (sys.argv[1], sys.argv[2], a, p, q, 2 * a / max(p, q)))" \
      "$eps" "$r" x "$alone" "$(cat "$OUT/pa")" "$(cat "$OUT/pb")"
    r=$((r + 1))
  done
done
