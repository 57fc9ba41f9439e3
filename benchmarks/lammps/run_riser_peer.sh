#!/bin/sh
# LAMMPS peer of the riser's particles-only box: the Table 3 box at
# eps_s = 0.0075 (8,217 particles) and 0.02 (21,912), the riser scene's contact law, dt and skin,
# cohesion off, no gas and no gravity, from the same initial state; each code timed over STEPS
# steps after 200 untimed ones, REPEATS times, cohbench on 1 and 2 threads, LAMMPS on 1 and 2 MPI
# ranks (where mpirun runs as this user).
# Usage: benchmarks/lammps/run_riser_peer.sh BUILD/bench_dem_throughput [OUTDIR]
# Env: STEPS (default 2000), REPEATS (default 2). Table: benchmarks/results/riser_dem.md.
set -eu
BENCH=$1
OUT=${2:-/tmp/cohbench-lammps-riser-peer}
STEPS=${STEPS:-2000}
REPEATS=${REPEATS:-2}
HERE=$(cd "$(dirname "$0")" && pwd)
DT=1.3050686478286975e-07   # the riser scene's dt, printed by --write-lammps-riser
EDAMP=0.9567                # Tsuji input giving LAMMPS restitution 0.97003 at 0.1 m/s (run_peer.sh)
mkdir -p "$OUT"
cd "$OUT"
MPI=""
if [ "$(id -u)" -eq 0 ]; then MPI="--allow-run-as-root"; fi
for eps in 0.0075 0.02; do
  "$BENCH" --write-lammps-riser "riser$eps.data" --eps "$eps" --seed 1
  n=$(awk '/ atoms$/ {print $1; exit}' "riser$eps.data")
  r=1
  while [ "$r" -le "$REPEATS" ]; do
    for th in 1 2; do "$BENCH" --peer-riser "$STEPS" --eps "$eps" --seed 1 --threads "$th"; done
    for np in 1 2; do
      mpirun $MPI -np "$np" lmp -log none -echo none -screen "riser$eps-np$np.txt" -var data "riser$eps.data" \
        -var edamp $EDAMP -var dt $DT -var steps "$STEPS" -in "$HERE/in.riser" >/dev/null
      awk -v n="$n" -v np="$np" '/Loop time/ {t = $4; s = $9} END {printf "lammps riser box: N %d steps %d procs %d particle_steps_per_s %.4g\n", n, s, np, s*n/t}' "riser$eps-np$np.txt"
    done
    r=$((r + 1))
  done
done
