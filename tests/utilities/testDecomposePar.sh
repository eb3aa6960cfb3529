#!/bin/bash
# decomposePar and reconstructPar end to end on a short granular collapse (2100 grains, their
# contact histories):
# - OpenFOAM's foamDictionary reads the decomposeParDict;
# - every grain lands in exactly one subdomain, and -particleDist shows which in a file that
#   ParaView's reader opens; the ghosts are counted within the grains' reach d_max (1 + 0.1);
# - a decomposed case is not decomposed again without -force;
# - the merged time is the written one (by id), and a run continued from it is the run continued
#   from the original bit for bit (its grains come in id order instead of by cell, and the DEM's
#   forces do not depend on the order), where losing the contact history moves the grains by
#   5e-5 m (the control that shows the comparison can fail);
# - bad input is refused with the case untouched.
set -u
python=$1 tutorial=$2
declare -A program=([createParticles]=$3 [isphDem]=$4 [decomposePar]=$5 [reconstructPar]=$6 [sphdemDictionary]=$7)
. "$(dirname "$0")/../common/ShellTestFunctions"

case=$work/collapse
cp -r "$tutorial/system" "$tutorial/constant" -t "$(mkdir -p "$case" && echo "$case")"
entry "$case/system/controlDict" endTime 0.02
entry "$case/system/controlDict" writeInterval 0.01
entry "$case/system/controlDict" writeFormat ascii
cat > "$case/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 3;
method             hsfc;
DICT
if command -v foamDictionary > /dev/null; then
    export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
    [ "$(foamDictionary -entry numberOfSubdomains -value "$case/system/decomposeParDict")" = 3 ] \
        || fail "foamDictionary cannot read decomposeParDict"
fi
run createParticles -case "$case"
run isphDem -case "$case"
run decomposePar -case "$case" -latestTime -particleDist
size() { "${program[sphdemDictionary]}" "$1/setProperties" -entry size -value; }
grep -q "^Ghosts = [1-9][0-9]* (.*), within 0.0038[45][0-9]* m (grain contacts " "$work/log.decomposePar" \
    || fail "decomposePar reports no ghosts within the grains' contact range: $(grep Ghosts "$work/log.decomposePar")"
# The distribution for ParaView, read with VTK's reader: every grain with its subdomain, all three used.
"$python" - "$case/VTK/decomposition/grains_0.02.vtp" "$(size "$case/0.02/grains")" <<'PY' || fail "VTK/decomposition/grains_0.02.vtp is not the distribution"
import sys, vtk
from vtk.util.numpy_support import vtk_to_numpy
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(sys.argv[1])
r.Update()
p = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("processor"))
sys.exit(not (len(p) == int(sys.argv[2]) and sorted(set(p.tolist())) == [0, 1, 2]))
PY
total=0
for p in 0 1 2; do
    [ -f "$case/processor$p/0.02/grains/contactHistory" ] || fail "processor$p has no contact history"
    [ -f "$case/processor$p/0.02/uniform/time" ] || fail "processor$p has no uniform/time"
    total=$((total + $(size "$case/processor$p/0.02/grains")))
done
[ "$total" = "$(size "$case/0.02/grains")" ] || fail "the subdomains hold $total grains, the case $(size "$case/0.02/grains")"
[ -d "$case/processor0/0" ] && fail "-latestTime decomposed the 0 directory too"

# Decomposed already: refused, the subdomains untouched.
before=$(ls -R "$case/processor0" | md5sum)
"${program[decomposePar]}" -case "$case" > "$work/log.again" 2>&1 && fail "decomposePar decomposed a decomposed case without -force"
grep -q -- "-force" "$work/log.again" || fail "the refusal does not name -force: $(cat "$work/log.again")"
[ "$(ls -R "$case/processor0" | md5sum)" = "$before" ] || fail "the refused decomposePar changed processor0"

mv "$case/0.02" "$work/original"
run reconstructPar -case "$case" -latestTime
compare() { "$python" "$(dirname "$0")/compareGrainTimes.py" "$@"; }
compare same "$work/original/grains" "$case/0.02/grains" || fail "the reconstructed 0.02 is not the written one"
run reconstructPar -case "$case" -newTimes
grep -q "Reconstructing time = 0.02" "$work/log.reconstructPar" && fail "-newTimes reconstructed 0.02 again"

# Continued 10 ms from the original and from the reconstructed time (and from it without its
# contact history): the largest difference of a grain's position.
continueFrom() {
    local dir=$work/$1
    mkdir -p "$dir" && cp -r "$case/system" "$case/constant" "$dir/" && cp -r "$2" "$dir/0.02"
    [ -n "${3:-}" ] && rm "$dir/0.02/grains/contactHistory"
    entry "$dir/system/controlDict" startTime 0.02
    entry "$dir/system/controlDict" endTime 0.03
    run isphDem -case "$dir"
}
continueFrom fromOriginal "$work/original"
continueFrom fromMerged "$case/0.02"
continueFrom withoutHistory "$case/0.02" drop
largest() { compare largest "$work/fromOriginal/0.03/grains" "$work/$1/0.03/grains"; }
merged=$(largest fromMerged) dropped=$(largest withoutHistory)
echo "continued 10 ms: from the merged time $merged m, without its contact history $dropped m"
"$python" -c "import sys; sys.exit(not ($merged == 0 and $dropped > 1e-8))" \
    || fail "from the merged time the grains moved $merged m from the original's run (expected: bit for bit), without history $dropped m (should exceed 1e-8)"

# Bad input: an unknown method lists the valid ones; a damaged contact history stops -force with
# the old subdomains kept; a missing subdomain time is named; nothing written.
sed -i 's/method .*/method scotch;/' "$case/system/decomposeParDict"
"${program[decomposePar]}" -case "$case" -force > "$work/log.bad" 2>&1 && fail "method scotch accepted"
grep -q "(hsfc rcb rib)" "$work/log.bad" || fail "the unknown method's error does not list the valid ones: $(cat "$work/log.bad")"
[ -d "$case/processor2/0.02" ] || fail "a refused decomposePar -force removed the old subdomains"
sed -i 's/method .*/method hsfc;/' "$case/system/decomposeParDict"
history=$case/0.02/grains/contactHistory
head -c "$(($(wc -c < "$history") / 2))" "$history" > "$work/half" && mv "$work/half" "$history"
"${program[decomposePar]}" -case "$case" -force -latestTime > "$work/log.bad" 2>&1 && fail "a truncated contactHistory was decomposed"
grep -q "contactHistory" "$work/log.bad" || fail "the error does not name the contactHistory: $(cat "$work/log.bad")"
[ -f "$case/processor2/0.02/grains/contactHistory" ] || fail "a refused decomposePar -force removed the old subdomains"
rm -r "$case/processor2/0.02" "$case/0.02"
"${program[reconstructPar]}" -case "$case" > "$work/log.bad" 2>&1 && fail "reconstructPar merged without processor2's time"
grep -q "processor2/0.02" "$work/log.bad" || fail "the error does not name processor2/0.02: $(cat "$work/log.bad")"
[ -d "$case/0.02" ] && fail "a refused reconstructPar wrote 0.02"
echo "decomposePar and reconstructPar: as expected"
