#!/bin/bash
# runTutorial.sh <project dir> <tutorial> <python>: runs a copy of tutorials/<tutorial> with the
# installed programs (Allwmake installs before ctest runs), then its checks if it has any.
set -eu
project=$1 name=$2 python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$project/tutorials/$name" "$work/$name"
cp "$project/tutorials/RunFunctions" "$work/"
export SPHDEM_PROJECT_DIR=$project
# A clean copy: results left in the source tree must not stand in for a run.
(cd "$work/$name" && ./Allclean > /dev/null && ./Allrun)
check="$project/tests/tutorials/check_$name.py"
if [ -f "$check" ]; then "$python" "$check" "$work/$name"; fi
echo "tutorial $name: ran and passed its checks"
