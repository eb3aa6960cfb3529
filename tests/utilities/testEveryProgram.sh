#!/bin/bash
# testEveryProgram.sh <program>...: every program of the project (the build's, named by CMake)
# answers -help (its usage, no line twice, exit 0) and -version (one line "<program>: sphdem
# <release>", exit 0), and refuses an unknown option with a non-zero exit, as OpenFOAM's programs do.
set -u
release=$(sed -n 's/^project(sphdem VERSION \([0-9.]*\).*/\1/p' "$(dirname "$0")/../../CMakeLists.txt")
status=0
count=0
for program in "$@"; do
    [ -x "$program" ] || { echo "$program: not an executable"; status=1; continue; }
    name=$(basename "$program")
    count=$((count + 1))
    out=$("$program" -help 2>&1) || { echo "$name -help: exit status $?"; status=1; }
    grep -qi "usage" <<< "$out" || { echo "$name -help printed no usage"; status=1; }
    repeated=$(grep -v '^[[:space:]]*$' <<< "$out" | sort | uniq -d | head -1)
    [ -z "$repeated" ] || { echo "$name -help prints a line twice: '$repeated'"; status=1; }
    out=$("$program" -version 2>&1) || { echo "$name -version: exit status $?"; status=1; }
    [ "$out" = "$name: sphdem $release" ] || { echo "$name -version printed '$out', expected '$name: sphdem $release'"; status=1; }
    "$program" -noSuchOption > /dev/null 2>&1 && { echo "$name accepted -noSuchOption"; status=1; }
done
[ "$count" -ge 11 ] || { echo "only $count programs given"; status=1; }
[ "$status" = 0 ] && echo "$count programs: -help, -version and an unknown option as expected"
exit $status
