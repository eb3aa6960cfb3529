#!/bin/bash
# ISPH figures (printed, never asserted):
#  1. steps per second and the per-phase split of the 2D dam break at ~20k and ~100k particles,
#     on 1 and 2 threads (about 30 steps from the start);
#  2. iterations and time per solve of each pressure solver on the pressure matrix of a still
#     water block at ~20k, ~100k and ~1M rows in 2D and 3D (3 steps each; CHOLMOD and
#     PBiCGStab(DILU) only up to 100k rows in 2D and 20k in 3D).
# Usage: tests/benchmarks/isphBenchmark.sh [quick|large]
#   quick: skip the 1M-row cases; large: only the 1M-row solver cases
set -eu
project=$(cd "$(dirname "$0")/../.." && pwd)
bin=$project/platforms/bin
export SPHDEM_PROJECT_DIR=$project
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$project/tests/benchmarks/BenchmarkFunctions"

if [ "${1:-}" != large ]; then
echo "## Dam break, 2D"
echo "| particles | threads | steps | steps/s | neighbours | predictor | assembly | solve | corrector | output |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for n in 100 224; do
    c="$work/damBreak$n"
    cp -r "$project/tutorials/damBreak" "$c"
    ( cd "$c"
      "$bin/sphdemDictionary" system/createParticlesDict -entry spacing -set "$(awk -v n=$n 'BEGIN{printf "%.8g", 0.05715 / n}')"
      "$bin/sphdemDictionary" system/controlDict -entry endTime -set "$(awk -v n=$n 'BEGIN{printf "%.3g", 0.2 / n}')"
      "$bin/sphdemDictionary" system/controlDict -entry writeInterval -set 1
      rm -rf 0 VTK; "$bin/createParticles" > log.createParticles
      for threads in 1 2; do
          rm -rf VTK [1-9]* 0.*
          OMP_NUM_THREADS=$threads "$bin/isphDem" > log.$threads 2>&1
          steps=$(grep -c '^Time' log.$threads)
          total=$(grep -E '^    total ' log.$threads | awk '{print $2}')
          share() { grep -E "^    $1" log.$threads | awk '{print $(NF-1)}'; }
          echo "| $(grep '^Set water' log.createParticles | awk '{print $3}') | $threads | $steps | $(awk -v s=$steps -v t=$total 'BEGIN{printf "%.1f", s / t}') | $(share 'neighbour search') | $(share predictor) | $(share 'pressure assembly') | $(share 'pressure solve') | $(share corrector) | $(share output) |"
      done )
done
echo
fi

echo "## Pressure solvers (still water block, 3 steps, 2 threads; time per solve)"
echo "| dimension | rows | solver | iterations | seconds per solve |"
echo "|---|---|---|---|---|"
sizes2="20000 100000 1000000"; sizes3="20000 100000 1000000"
[ "${1:-}" = quick ] && { sizes2="20000 100000"; sizes3="20000 100000"; }
[ "${1:-}" = large ] && { sizes2="1000000"; sizes3="1000000"; }
for dim in 2 3; do
    sizes=$sizes2; [ $dim = 3 ] && sizes=$sizes3
    for rows in $sizes; do
        c="$work/block${dim}_$rows"
        stillWaterBlock "$c" $dim $rows
        ( cd "$c"
          for s in "PCG DIC" "PCG diagonal" "PCG GAMG" "PCG BoomerAMG" "PBiCGStab DILU" "CHOLMOD none"; do
              set -- $s
              # Direct and ILU solvers beyond the sizes where they already lose by 10-500 times
              # (measured: CHOLMOD 3.3 s and PBiCGStab(DILU) 27.6 s per solve at 20k rows in 3D).
              [ "$1" = CHOLMOD ] && [ "$rows" -gt $((dim == 2 ? 200000 : 30000)) ] && continue
              [ "$1" = PBiCGStab ] && [ "$rows" -gt $((dim == 2 ? 200000 : 30000)) ] && continue
              "$bin/sphdemDictionary" system/fvSolution -entry solvers/p/solver -set "$1"
              if [ "$1" = CHOLMOD ]; then "$bin/sphdemDictionary" system/fvSolution -entry solvers/p/preconditioner -remove 2>/dev/null || true
              else "$bin/sphdemDictionary" system/fvSolution -entry solvers/p/preconditioner -set "$2"; fi
              rm -rf VTK [1-9]* 0.*
              if OMP_NUM_THREADS=2 timeout 900 "$bin/isphDem" > log.solve 2>&1; then
                  its=$(grep 'No Iterations' log.solve | awk '{s += $NF} END {printf "%.0f", s / NR}')
                  per=$(grep -E '^    pressure solve' log.solve | awk '{printf "%.3f", $3 / $NF}')
                  echo "| ${dim}D | $(grep 'Stabilized ISPH' log.solve | awk '{print $3}') | $1($2) | $its | $per |"
              else
                  echo "| ${dim}D | $rows | $1($2) | failed or > 900 s | |"
              fi
          done )
    done
done
