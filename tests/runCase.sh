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
# One rule for pictures: under postProcessing/ (the tutorial's own folder there, or a utility's).
stray=$(cd "$work/$name" && find . -name '*.png' -not -path '*/postProcessing/*' | head -3)
[ -z "$stray" ] || { echo "case $name: pictures outside postProcessing/: $stray" >&2; exit 1; }
check="$project/tests/tutorials/check_$name.py"
if [ -f "$check" ]; then "$python" "$check" "$work/$name"; fi
# A tutorial's ParaView state scripts, rendered by Debian's pvpython (tests/Alltest sets it up):
# the screenshots stay in the test's folder, screenshots/.
if [ -n "${SPHDEM_PARAVIEW_PREFIX:-}" ] && [ "${source%%/*}" = tutorials ]; then
    bash "$project/tests/paraview/renderStates.sh" "$work/$name" "$PWD/screenshots"
fi
echo "case $name: ran and passed its checks"
