#!/bin/bash
# testSphdemListTimes.sh <sphdemListTimes>: the listing and removal of time directories on a case
# of known times, as foamListTimes does them; -processor on a decomposed case, whose processors
# may differ in their last time (a run killed while writing), and the warning that a decomposed
# case holds times in its processor directories only.
set -o pipefail  # (a crash of sphdemListTimes fails the listing, not just its output)
list=$1
. "$(dirname "$0")/../common/ShellTestFunctions"
listed=$work  # the case that expect lists; its stderr goes to $work/stderr
expect() { # expect "<wanted output>" args...
    local wanted=$1; shift
    local got
    got=$("$list" -case "$listed" "$@" 2> "$work/stderr" | xargs) || fail "sphdemListTimes $*: exit status $?"
    [ "$got" = "$wanted" ] || fail "sphdemListTimes $*: printed '$got', expected '$wanted'"
}
mkdir -p "$work/system" "$work/constant"
for t in 0 0.05 0.1 0.15 1e-3 2; do mkdir "$work/$t"; done
mkdir "$work/VTK" "$work/0.orig"   # not times
expect "1e-3 0.05 0.1 0.15 2"                    # time order, 0 left out
expect "0 1e-3 0.05 0.1 0.15 2" -withZero
expect "2" -latestTime
expect "0.1 0.15" -time 0.1:0.15
expect "1e-3 0.05 2" -time :0.05,2
expect "0.15 2" -time 0.15:
"$list" -case "$work" -time 0.1: -rm > /dev/null || fail "-rm: exit status $?"
expect "1e-3 0.05"
[ -d "$work/0" ] && [ -d "$work/VTK" ] && [ -d "$work/0.orig" ] || fail "-rm removed what it did not select"
# Errors: a bad range names it; a case with nothing but 0 says so; both exit non-zero.
out=$("$list" -case "$work" -time 0.1-0.2 2>&1) && fail "a bad -time was accepted"
grep -q "expected times and ranges" <<< "$out" || fail "a bad -time: $out"
rm -rf "$work"/1e-3 "$work"/0.05
out=$("$list" -case "$work" 2>&1) && fail "a case with only 0 listed no error"
grep -q "no time directory but 0" <<< "$out" || fail "a case with only 0: $out"

# A decomposed case: processor1 has a last time processor0 lacks (as a kill between their writes
# leaves it). -processor lists what any processor has, and -rm removes it from each.
decomposed=$work/decomposed
for p in 0 1; do mkdir -p "$decomposed/processor$p/0" "$decomposed/processor$p/0.1" "$decomposed/processor$p/0.2"; done
mkdir -p "$decomposed/system" "$decomposed/0" "$decomposed/processor1/0.3"
listed=$decomposed
expect "0.1 0.2 0.3" -processor
expect "0 0.1 0.2 0.3" -processor -withZero
"$list" -case "$decomposed" -processor -latestTime -rm || fail "-processor -latestTime -rm: exit status $?"
expect "0.1 0.2" -processor
[ -d "$decomposed/processor1/0.2" ] && [ -d "$decomposed/processor0/0.2" ] || fail "-processor -rm removed more than the latest time"
"$list" -case "$decomposed" -processor -time 0.2 -rm || fail "-processor -time 0.2 -rm: exit status $?"
[ -d "$decomposed/processor0/0.2" ] || [ -d "$decomposed/processor1/0.2" ] && fail "-processor -rm left 0.2 on a processor"
# The case itself holds no time but 0: the listing says so, and warns where the times are.
out=$("$list" -case "$decomposed" 2>&1) && fail "the case without its own times listed no error"
grep -q "processor0 holds 1 time(s) the case does not (0.1): run reconstructPar" <<< "$out" \
    || fail "no warning that the times are in the processor directories: $out"
mkdir "$decomposed/0.1"
expect "0.1"
[ -s "$work/stderr" ] && fail "a warning although the case holds every time of processor0: $(cat "$work/stderr")"
out=$("$list" -case "$work" -processor 2>&1) && fail "-processor on a case not decomposed listed no error"
grep -q "the case is not decomposed" <<< "$out" || fail "-processor on a case not decomposed: $out"
echo "sphdemListTimes: lists, selects and removes as foamListTimes, of the case or its processors"
