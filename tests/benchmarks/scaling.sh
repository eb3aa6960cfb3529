#!/bin/bash
# Processes against threads (isphDem -parallel; grain-only cases, the only ones that run in
# parallel so far). For every process count P given: P processes of 1 thread against 1 process of
# P threads, interleaved (threads, processes, threads, ...) `repeats` times in one run, since this
# machine's speed drifts by 30-50% between minutes. Cases:
#  1. the granular collapse tutorial (2100 grains, 2D) from its start to 0.35 s: settling, then
#     the gate lifts and the grains run out across the seams;
#  2. a column four times as long and twice as high (about 17000 grains) to 0.05 s.
# Prints figures, never asserts: wall time per step (median), the speed-up of processes over
# threads, and from the last parallel run its ghosts, the largest against the mean grains of a
# process, every process's phase times, and the memory of each process (its largest resident
# set; per grain, from the difference between the two cases). Runs unchanged on a larger machine.
# Usage: tests/benchmarks/scaling.sh [repeats] [P...]     (defaults: 3 repeats, P = 2)
set -eu
project=$(cd "$(dirname "$0")/../.." && pwd)
repeats=${1:-3}
shift || true
counts=("${@:-2}")
unset OMP_WAIT_POLICY GOMP_SPINCOUNT
source "$project/etc/bashrc"
bin=$project/platforms/bin
[ -x "$bin/isphDem" ] || { echo "build first: $project/Allwmake" >&2; exit 1; }
command -v mpirun > /dev/null || { echo "mpirun is missing (Debian package mpi-default-bin)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
set_() { "$bin/sphdemDictionary" "$1" -entry "$2" -set "$3" > /dev/null; }

# makeCase DIR END [LENGTH HEIGHT]: the tutorial's column (or a larger one), no writes but the
# last, no function objects.
makeCase() {
    local c=$1
    mkdir -p "$c"
    cp -r "$project/tutorials/granularCollapse/system" "$project/tutorials/granularCollapse/constant" "$c/"
    set_ "$c/system/controlDict" endTime "$2"
    set_ "$c/system/controlDict" writeInterval "$2"
    "$bin/sphdemDictionary" "$c/system/controlDict" -entry functions -remove > /dev/null
    if [ -n "${3:-}" ]; then
        set_ "$c/system/createParticlesDict" L0 "$3"
        set_ "$c/system/createParticlesDict" fillHeight "$4"
        sed -i "s/min     (0.1 0);/min     ($3 0);/; s/max     (0.105 1);/max     ($(awk -v l="$3" 'BEGIN{print l + 0.005}') 1);/" \
            "$c/constant/demProperties"
    fi
    (cd "$c" && "$bin/createParticles" > log.createParticles 2>&1)
}
fresh() { rm -rf "$2" && mkdir -p "$2" && cp -r "$1/system" "$1/constant" "$1/0" "$2/"; }
seconds() { grep "^    total " "$1" | head -1 | awk '{print $2}'; }
steps() { grep -c "^Time = " "$1"; }
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }

runThreads() {  # runThreads CASE P: one process of P threads
    fresh "$1" "$work/run"
    (cd "$work/run" && OMP_NUM_THREADS=$2 "$bin/isphDem" > log 2>&1)
    cp "$work/run/log" "$work/log.threads"
}
runProcesses() {  # runProcesses CASE P: P processes of one thread
    fresh "$1" "$work/run"
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains %s;\nmethod rcb;\n' \
        "$2" > "$work/run/system/decomposeParDict"
    (cd "$work/run" && "$bin/decomposePar" > log.decomposePar 2>&1 &&
     OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe --bind-to none -np "$2" \
         sh -c '/usr/bin/time -f %M -o rss.$OMPI_COMM_WORLD_RANK "$0" -parallel' "$bin/isphDem" > log 2>&1)
    cp "$work/run/log" "$work/log.processes"
    for f in "$work/run"/rss.*; do echo "$(basename "$f" | cut -d. -f2) $(tail -1 "$f")"; done | sort -n > "$work/rss"
}

report() {  # report NAME CASE P small|large
    local threads=() processes=() k
    for k in $(seq "$repeats"); do
        runThreads "$2" "$3"
        threads+=("$(awk -v s="$(seconds "$work/log.threads")" -v n="$(steps "$work/log.threads")" 'BEGIN{print 1e3 * s / n}')")
        runProcesses "$2" "$3"
        processes+=("$(awk -v s="$(seconds "$work/log.processes")" -v n="$(steps "$work/log.processes")" 'BEGIN{print 1e3 * s / n}')")
    done
    local t p
    t=$(median "${threads[@]}") p=$(median "${processes[@]}")
    echo "== $1, P = $3: $(steps "$work/log.threads") steps"
    echo "   1 process x $3 threads: $t ms per step (runs: ${threads[*]})"
    echo "   $3 processes x 1 thread: $p ms per step (runs: ${processes[*]})"
    echo "   processes against threads: $(awk -v a="$t" -v b="$p" 'BEGIN{printf "%.2f", a / b}') times as fast"
    grep "ghosts within\|Grains per process" "$work/log.processes" | sed 's/^ */   /'
    sed -n '/^Wall time per phase per process/,/^$/p' "$work/log.processes" | sed 's/^/   /'
    local grains
    grains=$(grep -m1 "^DEM: .* grains" "$work/log.processes" | awk '{print $2}')
    while read -r rank kb; do echo "   processor$rank: $((kb / 1024)) MB resident"; done < "$work/rss"
    # For the memory a grain costs: the largest process's resident set against its grains.
    echo "$(sort -k2 -n "$work/rss" | tail -1 | awk '{print $2}') $(awk -v n="$grains" -v p="$3" 'BEGIN{printf "%.0f", n / p}')" > "$work/memory.$4"
}

# What a grain costs in memory: the largest resident set of the two cases' processes against the
# grains a process holds (the program's own memory, libraries and all, cancels).
perGrain() {
    read -r small grainsSmall < "$work/memory.small"
    read -r large grainsLarge < "$work/memory.large"
    echo "   memory per grain, P = $1: $(awk -v a="$small" -v b="$large" -v m="$grainsSmall" -v n="$grainsLarge" \
        'BEGIN{printf "%.0f", 1024 * (b - a) / (n - m)}') bytes ($((small / 1024)) MB for $grainsSmall grains a process, $((large / 1024)) MB for $grainsLarge)"
}

makeCase "$work/collapse" 0.35
makeCase "$work/wide" 0.05 0.4 0.46
for p in "${counts[@]}"; do
    report "granular collapse (2100 grains) to 0.35 s" "$work/collapse" "$p" small
    report "wide column (about 17000 grains) to 0.05 s" "$work/wide" "$p" large
    perGrain "$p"
done
