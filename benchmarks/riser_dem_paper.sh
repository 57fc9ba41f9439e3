#!/bin/sh
# Cost of `cohbench riser-dem` at the paper's sizes: the Table 3 box at
# eps_s = 0.0075 (8,216 particles) and 0.02 (21,909), cohesion on (the riser scene's default) and
# off, 1 and 2 OpenMP threads, for DURATION seconds of simulated time from the random initial state.
# Prints one row per run: particle-steps/s and the cost split from the run's summary (cost_s).
# Usage: benchmarks/riser_dem_paper.sh BUILD/cohbench [OUTDIR] ; env DURATION (default 0.002),
# REPEATS (default 2). Results: benchmarks/results/riser_dem.md.
set -eu
CLI=$1
OUT=${2:-/tmp/cohbench-riser-bench}
DURATION=${DURATION:-0.002}
REPEATS=${REPEATS:-2}
mkdir -p "$OUT"
echo "eps_s,cohesion,threads,repeat,particles,dem_steps,gas_steps,wall_s,particle_steps_per_s,pairs_s,neighbours_s,integration_s,hook_s,gas_s,coupling_s"
for eps in 0.0075 0.02; do
  for coh in on off; do
    for th in 1 2; do
      r=1
      while [ "$r" -le "$REPEATS" ]; do
        d="$OUT/e$eps-c$coh-t$th-r$r"
        rm -rf "$d"
        "$CLI" riser-dem --eps-s "$eps" --cohesion "$coh" --threads "$th" --duration "$DURATION" \
          --set riser.averaging_start=0 --set riser.checkpoint_interval=1000 --out "$d" --json > "$d.json"
        python3 - "$d.json" "$eps" "$coh" "$th" "$r" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); c = d["cost_s"]
print(",".join(sys.argv[2:6] + [str(d["particles"]), str(d["dem_steps"]), str(d["gas_steps"]),
      "%.2f" % d["wall_s"], "%.4g" % d["particle_steps_per_second"]] +
      ["%.2f" % c[k] for k in ("pairs", "neighbours", "integration", "external_force_hook", "gas", "coupling_transfer")]))
PY
        r=$((r + 1))
      done
    done
  done
done
