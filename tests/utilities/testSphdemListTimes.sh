#!/bin/bash
# testSphdemListTimes.sh <sphdemListTimes>: the listing and removal of time directories on a case
# of known times, as foamListTimes does them.
list=$1
. "$(dirname "$0")/../common/ShellTestFunctions"
expect() { # expect "<wanted output>" args...
    local wanted=$1; shift
    local got
    got=$("$list" -case "$work" "$@" | xargs) || fail "sphdemListTimes $*: exit status $?"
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
echo "sphdemListTimes: lists, selects and removes as foamListTimes"
