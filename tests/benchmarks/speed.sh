#!/bin/bash
# Speed against a fixed baseline (issue 25): builds the baseline commit's solver beside this tree
# (build/speedBaseline/<commit>, kept for the next run) and times both versions in the same run,
# interleaved (baseline, this tree, baseline, ...), so that the machine's drift of +-30-50%
# between minutes falls on both alike. Each version runs its own tutorial case, as a user has it.
# Prints figures, never asserts:
#  1. the Martin & Moyce dam break at a/40 (3200 water) to T = t sqrt(2g/a) = 4.24 on 2 threads:
#     wall time, steps and the ratio of the medians;
#  2. the gate collapse at 3 mm (7920 beads) to 1 s on 2 threads, the same (quick: to 0.1 s);
#  3. this tree's dam break on 1 and 2 threads (the speed-up two threads buy), and two dam breaks
#     of 2 threads side by side against one alone (how much a neighbour's run costs).
# Usage: tests/benchmarks/speed.sh [quick] [repeats]   (quick: the gate collapse to 0.1 s; 3 repeats)
#   SPEED_BASELINE=<commit> to compare against another commit (default dd68ead, issue 25's).
set -eu
project=$(cd "$(dirname "$0")/../.." && pwd)
quick=no; [ "${1:-}" = quick ] && { quick=yes; shift; }
repeats=${1:-3}
baseline=${SPEED_BASELINE:-dd68ead}
# As a user runs them: etc/bashrc's environment (OpenMP's default wait policy with a short
# spin, isphDem choosing its threads per step), nothing inherited from the caller's shell.
unset OMP_WAIT_POLICY GOMP_SPINCOUNT
source "$project/etc/bashrc"
bin=$project/platforms/bin
[ -x "$bin/isphDem" ] || { echo "build first: $project/Allwmake" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The baseline: its sources at that commit, its solver and pre-processor built in Release.
base=$project/build/speedBaseline/$(git -C "$project" rev-parse --short "$baseline")
baseSolver=$base/build/applications/solvers/isphDem/isphDem
baseCreateParticles=$base/build/utilities/preProcessing/createParticles/createParticles
if [ ! -x "$baseSolver" ]; then
    echo "building $baseline in $base (once)" >&2
    rm -rf "$base" && mkdir -p "$base/src"
    git -C "$project" archive "$baseline" | tar -x -C "$base/src"
    cmake -S "$base/src" -B "$base/build" -DCMAKE_BUILD_TYPE=Release > "$base/log.cmake"
    cmake --build "$base/build" -j "$(nproc)" --target isphDem createParticles > "$base/log.build"
fi
# Its libraries from its own build tree (an LD_LIBRARY_PATH to this tree's would time this tree twice).
ldd "$baseSolver" | grep -q "$base/build" || { echo "the baseline's isphDem does not load its own libraries" >&2; exit 1; }

# caseCopy version tutorial dir: a copy of that version's tutorial, its particles made.
caseCopy()
{
    local sources=$project createParticles=$bin/createParticles
    [ "$1" = baseline ] && { sources=$base/src; createParticles=$baseCreateParticles; }
    cp -r "$sources/tutorials/$2" "$3"
    ( cd "$3" && shift 3 && while [ $# -gt 0 ]; do "$bin/sphdemDictionary" "$1" -entry "$2" -set "$3" > /dev/null; shift 3; done
      "$createParticles" > log.createParticles 2>&1 ) || { echo "createParticles failed in $3" >&2; exit 1; }
}

# timedRun version dir threads: runs the solver there; prints "seconds steps".
timedRun()
{
    local solver=$bin/isphDem start end
    [ "$1" = baseline ] && solver=$baseSolver
    ( cd "$2" && rm -rf [0-9]*.[0-9]* [1-9]* postProcessing
      start=$(date +%s.%N)
      OMP_NUM_THREADS=$3 "$solver" > log.isphDem 2>&1 || { echo "isphDem failed in $2" >&2; exit 1; }
      end=$(date +%s.%N)
      echo "$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.1f", b - a}') $(grep -c '^Time = ' log.isphDem)" )
}

median() { tr ' ' '\n' | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# compare title tutorial edits...: interleaved repeats of both versions on 2 threads.
compare()
{
    local title=$1 tutorial=$2 version r out times
    shift 2
    echo "## $title (2 threads, $repeats repeats interleaved)"
    echo "| version | wall times (s) | steps | median (s) |"
    echo "|---|---|---|---|"
    for version in baseline tree; do caseCopy $version "$tutorial" "$work/$tutorial.$version" "$@"; done
    declare -A seconds steps
    for r in $(seq "$repeats"); do
        for version in baseline tree; do
            out=$(timedRun $version "$work/$tutorial.$version" 2)
            seconds[$version]="${seconds[$version]:-} ${out% *}" steps[$version]=${out#* }
        done
    done
    for version in baseline tree; do
        times=${seconds[$version]}
        echo "| $version$([ $version = baseline ] && echo " ($baseline)") |$times | ${steps[$version]} | $(echo $times | median) |"
    done
    echo "speed-up: $(awk -v a="$(echo ${seconds[baseline]} | median)" -v b="$(echo ${seconds[tree]} | median)" 'BEGIN{printf "%.2f", a / b}')x"
    echo
}

damBreak=(system/controlDict endTime 0.2288 system/controlDict writeInterval 0.02)
compare "Martin & Moyce dam break, a/40, to T = 4.24" damBreak "${damBreak[@]}"
gateEnd=1; [ $quick = yes ] && gateEnd=0.1
compare "Gate collapse, 3 mm, to $gateEnd s" gateCollapse system/controlDict endTime $gateEnd

echo "## This tree's dam break: threads and a neighbour's run"
echo "| run | wall times (s) | median (s) |"
echo "|---|---|---|"
caseCopy tree damBreak "$work/threads" "${damBreak[@]}"
caseCopy tree damBreak "$work/neighbour" "${damBreak[@]}"
declare -A t
for r in $(seq "$repeats"); do
    for threads in 1 2; do out=$(timedRun tree "$work/threads" $threads); t[$threads]="${t[$threads]:-} ${out% *}"; done
    timedRun tree "$work/neighbour" 2 > "$work/beside" &
    out=$(timedRun tree "$work/threads" 2); wait
    t[pair]="${t[pair]:-} ${out% *} $(cut -d' ' -f1 "$work/beside")"
done
for k in 1 2 pair; do
    echo "| $([ $k = pair ] && echo "2 threads, two runs side by side" || echo "$k thread(s), alone") |${t[$k]} | $(echo ${t[$k]} | median) |"
done
echo "two threads buy $(awk -v a="$(echo ${t[1]} | median)" -v b="$(echo ${t[2]} | median)" 'BEGIN{printf "%.2f", a / b}')x;" \
     "a run beside another takes $(awk -v a="$(echo ${t[pair]} | median)" -v b="$(echo ${t[2]} | median)" 'BEGIN{printf "%.2f", a / b}')x as long as alone"
