#!/bin/bash
# The project's performance targets, each against a yardstick measured in the same run on the
# same machine (figures printed, never asserted):
#  1. STREAM triad, 1 and 2 threads: the machine's memory bandwidth.
#  2. ISPH pair sweeps, 3D still water (about 110k water particles, h = 1.3 dx: 73 neighbours in
#     the kernel support): particle-updates per second per core of each phase made of pair
#     sweeps (predictor, pressure assembly, corrector; target >= 1 M), and of the neighbour
#     search. Steady steps: a run of 1 step is subtracted from a run of 11, so the first step's
#     allocation (hundreds of MB touched for the first time) is left out.
#  3. The pressure solve of the same block with PCG(diagonal) (PcgSolver): the bytes one
#     iteration moves (the matrix, 12 bytes per non-zero with its 4-byte column, and its 4-byte
#     row offsets; p read and q written by the product; x, p, r, q and the inverse diagonal read
#     and x, r, z written by the update; z and p read and p written by the new direction:
#     108 bytes per row), over its time, against the STREAM triad on as many threads (target >= 50%).
#  4. DEM grain-steps per second against LAMMPS's gran/hooke/history on the same grains
#     (tests/benchmarks/lammpsGranular.sh; target ratio >= 1), 1 and 2 threads or processes.
#  5. A whole coupled step, the gate collapse at 3 mm (7920 beads) for 0.03 s: wall time per step
#     on 1 and 2 threads (target speed-up >= 1.7), and per phase.
# Usage: tests/benchmarks/targets.sh [quick]   (quick: the DEM at 1e4 grains only)
set -eu
project=$(cd "$(dirname "$0")/../.." && pwd)
bin=$project/platforms/bin bench=$project/build/tests/benchmarks
# The default wait policy (threads spin between loops), as a user's run has it.
export SPHDEM_PROJECT_DIR=$project OMP_PROC_BIND=true
unset OMP_WAIT_POLICY
[ -x "$bench/benchmarkStream" ] || { echo "build first: $project/Allwmake" >&2; exit 1; }
. "$project/tests/benchmarks/BenchmarkFunctions"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "## 1. STREAM triad"
declare -A stream
for t in 1 2; do
    line=$(OMP_NUM_THREADS=$t "$bench/benchmarkStream")
    echo "$line"
    stream[$t]=$(echo "$line" | awk '{print $(NF - 1)}')
done

echo; echo "## 2-3. ISPH pair sweeps and the pressure solve, 3D still water"
c="$work/block"
stillWaterBlock "$c" 3 110000
"$bin/sphdemDictionary" "$c/system/fvSolution" -entry solvers/p/solver -set PCG > /dev/null
"$bin/sphdemDictionary" "$c/system/fvSolution" -entry solvers/p/preconditioner -set diagonal > /dev/null
steps=10
iterations() { awk 'match($0, /No Iterations [0-9]+/) { s += substr($0, RSTART + 14, RLENGTH - 14) } END { print s }' "$1"; }
# steadySeconds first long phase: the phase's seconds in the long run's steps after the first
steadySeconds() { awk -v a="$(phaseSeconds "$2" "$3")" -v b="$(phaseSeconds "$1" "$3")" 'BEGIN { print a - b }'; }
for t in 1 2; do
    for k in 1 $((steps + 1)); do
        setSteps "$c" $k
        (cd "$c" && rm -rf VTK [1-9]* 0.0* && OMP_NUM_THREADS=$t "$bin/isphDem" > log.$t.$k 2>&1) \
            || { echo "isphDem failed on the 3D block; the end of its log:" >&2; tail -5 "$c/log.$t.$k" >&2; exit 1; }
    done
done
echo "| threads | water | pairs per particle | phase | s per step | M particle-updates/s per core | target 1 M |"
echo "|---|---|---|---|---|---|---|"
for t in 1 2; do
    first="$c/log.$t.1" long="$c/log.$t.$((steps + 1))"
    n=$(awk '/^Stabilized ISPH/ {print $3}' "$long")
    pairs=$(awk '/^Neighbour pairs/ {print $3}' "$long")
    for phase in "neighbour search" predictor "pressure assembly" corrector; do
        s=$(steadySeconds "$first" "$long" "$phase")
        awk -v t=$t -v n="$n" -v p="$pairs" -v ph="$phase" -v s="$s" -v k="$steps" 'BEGIN {
            rate = n * k / s / t / 1e6
            printf "| %d | %d | %.1f | %s | %.3f | %.2f | %s |\n", t, n, p, ph, s / k, rate, (rate >= 1 ? "met" : "not met") }'
    done
done
echo
echo "| threads | rows | non-zeros per row | iterations per solve | ms per iteration | GB/s moved | STREAM GB/s | share | target 50% |"
echo "|---|---|---|---|---|---|---|---|---|"
for t in 1 2; do
    first="$c/log.$t.1" long="$c/log.$t.$((steps + 1))"
    rows=$(awk '/^Neighbour pairs/ {print $9}' "$long")
    nzr=$(awk '/^Neighbour pairs/ {print $11}' "$long")
    its=$(( $(iterations "$long") - $(iterations "$first") ))
    s=$(steadySeconds "$first" "$long" "pressure solve")
    awk -v t=$t -v r="$rows" -v z="$nzr" -v i="$its" -v k="$steps" -v s="$s" -v st="${stream[$t]}" 'BEGIN {
        bytes = r * (12 * z + 4 + 16 + 64 + 24)   # matrix, offsets; product, update, direction
        per = s / i
        gbs = bytes / per / 1e9
        printf "| %d | %d | %.1f | %.0f | %.3f | %.1f | %.1f | %.0f%% | %s |\n", t, r, z, i / k, 1e3 * per, gbs, st, 100 * gbs / st, (gbs >= 0.5 * st ? "met" : "not met") }'
done

echo; echo "## 4. DEM against LAMMPS (the same grains; benchmarkDem and lammpsGranular.sh)"
echo "| grains | threads / processes | sphdem M grain-steps/s | LAMMPS M grain-steps/s | ratio | target 1 |"
echo "|---|---|---|---|---|---|"
sizes="10000 100000"; [ "${1:-}" = quick ] && sizes=10000
rate() { echo "$1" | sed -E 's/.*: +([0-9.]+) M grain-steps.*/\1/'; }  # of a benchmarkDem or LAMMPS line
for dim in 2 3; do
    for n in $sizes; do
        for t in 1 2; do
            ours=$(OMP_NUM_THREADS=$t "$bench/benchmarkDem" $dim $n)
            theirs=$(OMP_NUM_THREADS=1 bash "$project/tests/benchmarks/lammpsGranular.sh" $dim $n $t)
            a=$(rate "$ours") b=$(rate "$theirs")
            grains=$(echo "$ours" | awk '{print $3}')
            awk -v d=$dim -v g="$grains" -v t=$t -v a="$a" -v b="$b" 'BEGIN {
                printf "| %dD %d | %d | %.2f | %.2f | %.2f | %s |\n", d, g, t, a, b, a / b, (a >= b ? "met" : "not met") }'
        done
    done
done

echo; echo "## 5. A coupled step: gateCollapse (3 mm, 7920 beads) to 0.03 s"
c="$work/gate"
cp -r "$project/tutorials/gateCollapse" "$c"
(cd "$c" && ./Allclean > /dev/null && "$bin/sphdemDictionary" system/controlDict -entry endTime -set 0.03 > /dev/null \
    && "$bin/sphdemDictionary" system/controlDict -entry writeInterval -set 1 > /dev/null \
    && "$bin/createParticles" > log.createParticles)
for t in 1 2; do
    (cd "$c" && rm -rf VTK 0.0* && OMP_NUM_THREADS=$t "$bin/isphDem" > log.$t 2>&1)
done
/usr/bin/python3 - "$c/log.1" "$c/log.2" "$project/utilities/postProcessing" <<'EOF'
import sys
sys.path.insert(0, sys.argv[3])
import sphdemPost
(k1, one), (k2, two) = sphdemPost.wall_time_per_phase(sys.argv[1]), sphdemPost.wall_time_per_phase(sys.argv[2])
print(f"{k1} steps on 1 thread, {k2} on 2")
print("| phase | ms per step, 1 thread | 2 threads | speed-up |")
print("|---|---|---|---|")
for name in one:
    if one[name] > 0 and name in two and two[name] > 0:
        print(f"| {name} | {1e3 * one[name] / k1:.2f} | {1e3 * two[name] / k2:.2f} | {one[name] / k1 / (two[name] / k2):.2f} |")
total = (one["total"] / k1) / (two["total"] / k2)
print(f"whole step: speed-up {total:.2f} on 2 threads (target 1.7: {'met' if total >= 1.7 else 'not met'})")
EOF
