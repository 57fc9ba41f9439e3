#!/bin/sh
# LAMMPS peer of the cohbench DEM engine. Same initial state, same dt, same skin.
# Usage: benchmarks/lammps/run_peer.sh BUILD/bench_dem_throughput [OUTDIR]
# Env: STEPS471 (default 300000, ~1.3 relaxation times at 200 1/s), STEPS22K (default 2000).
# Prints one line per run; the table is benchmarks/results/dem_throughput.md.
set -eu
BENCH=$1
OUT=${2:-/tmp/cohbench-lammps-peer}
STEPS471=${STEPS471:-300000}
STEPS22K=${STEPS22K:-2000}
HERE=$(cd "$(dirname "$0")" && pwd)
DT=1.3050686478286975e-07   # t_c(1 m/s)/50, printed by --write-lammps-data
EDAMP=0.9567                # Tsuji input giving LAMMPS restitution 0.97003 at 0.1 m/s (cohbench: 0.97009)
mkdir -p "$OUT"
cd "$OUT"
lmp -log none -echo none -screen restitution.txt -var edamp $EDAMP -var dt $DT -in "$HERE/in.restitution" >/dev/null
echo "lammps restitution at 0.1 m/s: $(grep RESTITUTION restitution.txt | awk '{print $2}')"
"$BENCH" --write-lammps-data n471.data --particles 471 --eps 0.1 --seed 1
"$BENCH" --write-lammps-data n22k.data --particles 22000 --eps 0.02 --seed 1
for run in 1 2; do
  "$BENCH" --peer-run $STEPS471 --particles 471 --eps 0.1 --threads 1
  lmp -log none -echo none -screen shear471.txt -var data n471.data -var edamp $EDAMP -var dt $DT \
      -var steps $STEPS471 -in "$HERE/in.shear" >/dev/null
  awk '/Loop time/ {t += $4; s += $9} END {printf "lammps: N 471 steps %d procs 1 particle_steps_per_s %.4g\n", s, s*471/t}' shear471.txt
  echo "lammps: theta_m2_s2 $(grep THETA_MEAN shear471.txt | awk '{print $2}') (last two thirds)"
done
for th in 1 2; do "$BENCH" --peer-run $STEPS22K --particles 22000 --eps 0.02 --threads $th; done
lmp -log none -echo none -screen shear22k.txt -var data n22k.data -var edamp $EDAMP -var dt $DT \
    -var steps $STEPS22K -in "$HERE/in.shear" >/dev/null
awk '/Loop time/ {t += $4; s += $9} END {printf "lammps: N 22000 steps %d procs 1 particle_steps_per_s %.4g\n", s, s*22000/t}' shear22k.txt
