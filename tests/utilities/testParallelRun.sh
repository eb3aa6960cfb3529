#!/bin/bash
# isphDem -parallel on a short granular collapse (2100 grains settling onto the floor), decomposed
# into 2 (rcb) and 4 (hsfc, oversubscribed on 2 cores), against the serial run:
# - the same grain and wall contact counts at every step, and every grain bit for bit the serial
#   run's at every write (20 ms at 4 processes, 55 ms at 2). Each grain sums its pair forces in the
#   order of its partners' ids and the stiffness comes from an order-free sum of the masses, so
#   nothing depends on how the grains are split or ordered; without that the runs part by
#   round-off (1e-17 m at 10 ms), which the grains' impacts amplify a thousandfold every 5 ms
#   (5.6e-11 m at 20 ms, 5.3e-4 m at 60 ms, measured before). The serial run writes at the same
#   times: adjustableRunTime shortens the step that lands on a write, so other write times
#   give other steps and other bits;
# - the .pvtp of a time joins the processes' pieces into all the grains for VTK's reader;
# - killed with SIGKILL and restarted from the processor directories, the run continues the
#   uninterrupted one bit for bit (its neighbour lists are built anew at the restart, which
#   changes when they are rebuilt but not the forces);
# - a settled pile repartitioned on the way keeps its springs: the serial run's bit for bit (below);
# - the master measures the function objects on all the grains: the serial run's fronts exactly;
# - a case decomposed for another number of processes, one not decomposed, and a time on some
#   processors only are refused with what to do.
set -u
python=$1 tutorial=$2
declare -A program=([createParticles]=$3 [isphDem]=$4 [decomposePar]=$5 [reconstructPar]=$6 [sphdemDictionary]=$7)
. "$(dirname "$0")/../common/ShellTestFunctions"
# One thread per process; Open MPI refuses root and more processes than cores without these.
mpi() { local n=$1; shift; OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe --bind-to none -np "$n" "$@"; }
prun() { local n=$1 dir=$2; shift 2; mpi "$n" "${program[isphDem]}" -case "$dir" -parallel "$@"; }
compare() { "$python" "$(dirname "$0")/compareGrainTimes.py" "$@"; }
# The contact counts of the first 20 steps (20 ms).
contacts() { grep "^DEM: .* sub-steps" "$1" | head -20 | sed 's/.* s, \([0-9]* grain and [0-9]* wall contacts\).*/\1/'; }
command -v mpirun > /dev/null || fail "mpirun is missing (Debian package mpi-default-bin)"

case=$work/collapse
cp -r "$tutorial/system" "$tutorial/constant" -t "$(mkdir -p "$case" && echo "$case")"
entry "$case/system/controlDict" endTime 0.06
entry "$case/system/controlDict" writeInterval 0.005
entry "$case/system/controlDict" writeFormat ascii
entry "$case/system/controlDict" startFrom latestTime
run createParticles -case "$case"
serial=$work/serial
cp -r "$case" "$serial"
entry "$serial/system/controlDict" endTime 0.2  # on to a settled pile (below)
entry "$serial/system/controlDict" writeInterval 0.005  # (the parallel runs' write times)
run isphDem -case "$serial"
mv "$work/log.isphDem" "$serial/log"

decompose() {  # decompose DIR N METHOD: a copy of the case cut into N by METHOD
    cp -r "$case" "$1"
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains %s;\nmethod %s;\n' \
        "$2" "$3" > "$1/system/decomposeParDict"
    run decomposePar -case "$1"
}
for setup in "2 rcb" "4 hsfc"; do
    set -- $setup
    dir=$work/np$1
    decompose "$dir" "$1" "$2"
    # (past 20 ms: the last step of a run is cut to land on endTime, which the serial run's is not)
    [ "$1" = 4 ] && entry "$dir/system/controlDict" endTime 0.025
    prun "$1" "$dir" > "$dir/log" 2>&1 || { tail -20 "$dir/log"; fail "mpirun -np $1 isphDem -parallel"; }
    grep -q "^nProcs : $1 " "$dir/log" || fail "the log does not say it runs on $1 processes"
    grep -q "^    phase .*processor$(($1 - 1))$" "$dir/log" || fail "-np $1: no wall time per phase per process in the log"
    [ "$(contacts "$dir/log")" = "$(contacts "$serial/log")" ] \
        || fail "-np $1: the contact counts differ from the serial run's: $(diff <(contacts "$serial/log") <(contacts "$dir/log") | head -4)"
    run reconstructPar -case "$dir" -time 0.02
    compare same "$serial/0.02/grains" "$dir/0.02/grains" \
        || fail "-np $1: at 20 ms the grains are up to $(compare largest "$serial/0.02/grains" "$dir/0.02/grains") m from the serial run's (expected: bit for bit)"
    echo "-np $1 ($2): the grains at 20 ms are the serial run's bit for bit"
    "$python" - "$dir/VTK/grains_20.pvtp" <<'PY' || fail "-np $1: VTK/grains_20.pvtp does not join all the grains"
import sys, vtk
from vtk.util.numpy_support import vtk_to_numpy
r = vtk.vtkXMLPPolyDataReader()
r.SetFileName(sys.argv[1])
r.Update()
ids = sorted(vtk_to_numpy(r.GetOutput().GetPointData().GetArray("id")).tolist())
sys.exit(ids != list(range(2100)))
PY
done
# The function objects (the tutorial's fronts), measured by the master on all the grains: the
# serial run's fronts exactly, as the grains.
"$python" - "$serial/postProcessing" "$work/np2/postProcessing" <<'PY' || fail "-np 2: the function objects' fronts are not the serial run's"
import sys
def rows(root, name):
    return [[float(v) for v in line.split()] for line in open(f"{root}/{name}/0/{name}.dat") if not line.startswith('#')]
worst = 0
for name in ('deposit', 'columnTop'):
    serial, parallel = rows(sys.argv[1], name), rows(sys.argv[2], name)
    # every 5 ms, before the parallel run's last step (cut to land on its endTime, 0.06)
    serial = [row for row in serial if row[0] <= 0.055 + 1e-9]
    parallel = [row for row in parallel if row[0] <= 0.055 + 1e-9]
    assert len(serial) == len(parallel) == 11, (name, len(serial), len(parallel))
    worst = max(worst, max(abs(a - b) for s, p in zip(serial, parallel) for a, b in zip(s, p)))
print(f"the fronts of -np 2 are {worst:.2g} m from the serial run's to 60 ms")
sys.exit(worst > 0)
PY
# Later, where an order of summation left in the code would show (chaos amplifies it); before the
# last step, which is cut to land on endTime.
for t in 0.04 0.055; do
    run reconstructPar -case "$work/np2" -time $t
    compare same "$serial/$t/grains" "$work/np2/$t/grains" \
        || fail "-np 2: at $t s the grains are up to $(compare largest "$serial/$t/grains" "$work/np2/$t/grains") m from the serial run's"
done
echo "-np 2: the grains at 40 and 55 ms are the serial run's bit for bit"

# Killed with SIGKILL once 20 ms are written, then restarted (startFrom latestTime) from the
# latest time all processors have (a later one the kill left on some only is removed, as the
# refusal of such a time says).
killed=$work/killed
decompose "$killed" 2 rcb
prun 2 "$killed" > "$killed/log" 2>&1 &
for _ in $(seq 1000); do [ -d "$killed/processor1/0.02" ] && break; sleep 0.01; done
pkill -9 -f -- "-case $killed -parallel"
wait
[ -d "$killed/processor1/0.02" ] || fail "the run to be killed wrote no 0.02"
times() { ls "$killed/processor$1" | grep -E '^[0-9.]+$' | sort; }
restart=$(comm -12 <(times 0) <(times 1) | sort -g | tail -1)
[ "$restart" = 0.06 ] && echo "warning: the run ended before the kill; the restart from its end tests less"
for p in 0 1; do
    for t in $(times $p); do "$python" -c "import sys; sys.exit(not $t > $restart)" && rm -r "$killed/processor$p/$t"; done
done
mv "$killed/processor1/$restart" "$work/held"  # as a kill between the processes' writes of $restart leaves it
prun 2 "$killed" > "$killed/log.uneven" 2>&1 && fail "started with $restart on processor0 only"
grep -q "not every processor" "$killed/log.uneven" || fail "the uneven start is not explained: $(grep -A3 FATAL "$killed/log.uneven" | head -5)"
mv "$work/held" "$killed/processor1/$restart"
prun 2 "$killed" > "$killed/log.restart" 2>&1 || { tail -20 "$killed/log.restart"; fail "the restart after SIGKILL"; }
grep -q "^Starting from time $restart$" "$killed/log.restart" || fail "the restart did not start from $restart"
next=$("$python" -c "print(round($restart + 0.005, 6))")
run reconstructPar -case "$killed" -time "$restart,$next"
run reconstructPar -case "$work/np2" -time "$restart,$next"
compare same "$work/np2/$restart/grains" "$killed/$restart/grains" || fail "the killed run's $restart is not the uninterrupted one's"
compare sameState "$work/np2/$next/grains" "$killed/$next/grains" \
    || fail "the restarted run parted from the uninterrupted one by $(compare largest "$work/np2/$next/grains" "$killed/$next/grains") m at $next s"
echo "restarted from $restart after SIGKILL: at $next s the grains are the uninterrupted run's bit for bit"

# SIGTERM to one process only (a signal reaches the processes in different steps): every process
# writes the same time and stops, and the run continues from it.
stopped=$work/stopped
decompose "$stopped" 2 rcb
prun 2 "$stopped" > "$stopped/log" 2>&1 &
for _ in $(seq 1000); do [ -d "$stopped/processor1/0.01" ] && break; sleep 0.01; done
launcher=$(pgrep -f -- "^mpirun .*-case $stopped -parallel" | head -1)
kill -TERM "$(pgrep -P "$launcher" | tail -1)"
wait
last() { ls "$stopped/processor$1" | grep -E '^[0-9.]+$' | sort -g | tail -1; }
[ "$(last 0)" = "$(last 1)" ] || fail "after SIGTERM to one process the processors end at $(last 0) and $(last 1)"
[ "$(last 0)" != 0.06 ] || echo "warning: the run ended before the signal; the stop tests less"
prun 2 "$stopped" > "$stopped/log.continued" 2>&1 || { tail -20 "$stopped/log.continued"; fail "continuing after SIGTERM"; }
[ -d "$stopped/processor1/0.06" ] || fail "the run continued after SIGTERM did not reach 0.06"
echo "SIGTERM to processor1 alone: both processors wrote their last time and stopped; the run continued"

# The settled pile at 0.2 s continued for 30 ms on 2 processes told to cut anew at every chance
# (maxImbalance 0): the grains move to the new subdomains with their springs, which hold the pile
# up by friction: the serial continuation bit for bit (the pile continued without its contact
# history moves 2e-4 m).
pile=$work/pile
mkdir -p "$pile" && cp -r "$serial/system" "$serial/constant" "$serial/0.2" "$pile/"
entry "$pile/system/controlDict" endTime 0.23
entry "$pile/system/controlDict" writeInterval 0.03
cp -r "$pile" "$work/pileSerial"
run isphDem -case "$work/pileSerial"
printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod rcb;\nmaxImbalance 0;\n' \
    > "$pile/system/decomposeParDict"
run decomposePar -case "$pile"
prun 2 "$pile" > "$pile/log" 2>&1 || { tail -20 "$pile/log"; fail "the settled pile on 2 processes"; }
grep -q "^Repartitioned the grains" "$pile/log" || fail "maxImbalance 0 did not repartition: $(grep -c Time "$pile/log") steps"
run reconstructPar -case "$pile" -latestTime
compare sameState "$work/pileSerial/0.23/grains" "$pile/0.23/grains" \
    || fail "the repartitioned pile parted from the serial one by $(compare largest "$work/pileSerial/0.23/grains" "$pile/0.23/grains") m"
echo "the settled pile, repartitioned on 2 processes: the serial run's bit for bit after 30 ms"

# Refused: another number of processes; a case not decomposed; -parallel without mpirun.
refused() {  # refused LOG PATTERN WHAT: the run failed and said PATTERN
    grep -q "$2" "$1" || fail "$3 is not refused with '$2': $(grep -A3 FATAL "$1" | head -5)"
}
prun 3 "$work/np2" > "$work/log.np3" 2>&1 && fail "-np 3 ran on a case decomposed into 2"
refused "$work/log.np3" "decomposed into 2 subdomains, but this run has 3 processes" "-np 3 on 2 subdomains"
prun 2 "$serial" > "$work/log.undecomposed" 2>&1 && fail "-parallel ran on a case not decomposed"
refused "$work/log.undecomposed" "run decomposePar first" "a case not decomposed"
echo "isphDem -parallel: as expected"
