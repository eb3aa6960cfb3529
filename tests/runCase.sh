#!/bin/bash
# runCase.sh <project dir> <case dir, relative to the project> <python> [Allrun options]: runs a clean copy of a case
# (a tutorial or a validation case) in a scratch folder with the installed programs (Allwmake
# installs before ctest runs), then tests/tutorials/check_<case name>.py on it if that exists.
set -eu
project=$1 source=$2 python=$3
shift 3
name=$(basename "$source")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$project/$source" "$work/$name"
# The environment a user has after sourcing etc/bashrc: the copy finds RunFunctions through it.
. "$project/etc/bashrc"
# A clean copy: results left in the source tree must not stand in for a run.
(cd "$work/$name" && ./Allclean > /dev/null && ./Allrun "$@")
check="$project/tests/tutorials/check_$name.py"
if [ -f "$check" ]; then "$python" "$check" "$work/$name"; fi
echo "case $name: ran and passed its checks"
