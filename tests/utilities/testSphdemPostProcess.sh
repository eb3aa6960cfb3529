#!/bin/bash
# testSphdemPostProcess.sh <project dir>: sphdemPostProcess reproduces a run's own function-object
# files from its written times. A copy of tutorials/gateCollapse (water, 7920 beads, the fronts,
# grain and porosity statistics at every write time) runs to 0.03 s writing every 0.01 s; then
# sphdemPostProcess over the written times must give the same rows byte for byte (positions,
# velocities, spins and porosities read back exactly, the rotational energy from the DEM's moments
# of inertia). -func chooses objects; a forces object, which needs the solver's step, is refused.
project=$1
. "$(dirname "$0")/../common/ShellTestFunctions"
. "$project/etc/bashrc"
cp -r "$project/tutorials/gateCollapse" "$work/case"
cd "$work/case" || exit 1
./Allclean > /dev/null
sphdemDictionary system/controlDict -entry endTime -set 0.03 > /dev/null
sphdemDictionary system/controlDict -entry writeInterval -set 0.01 > /dev/null
createParticles > log.createParticles 2>&1 || fail "createParticles"
OMP_NUM_THREADS=1 isphDem > log.isphDem 2>&1 || fail "isphDem: $(tail -5 log.isphDem)"

# The run measured at its write times 0.01, 0.02, 0.03 (not at 0): the same times from the files.
sphdemPostProcess -time '0.005:' > log.sphdemPostProcess 2>&1 || fail "sphdemPostProcess: $(tail -5 log.sphdemPostProcess)"
count=0
for name in waterFront beadFront beads porosity; do
    run=postProcessing/$name/0/$name.dat post=postProcessing/$name/0.01/$name.dat
    [ -f "$post" ] || fail "sphdemPostProcess wrote no $post"
    [ "$(grep -vc '^#' "$run")" = 3 ] || fail "$run: expected the 3 write times' rows"
    cmp -s "$run" "$post" || fail "$post differs from the run's $run: $(diff "$run" "$post" | head -4)"
    count=$((count + 1))
done

# -func runs the objects named; a forces object is refused, naming it.
rm -rf postProcessing/*/0.01
sphdemPostProcess -func beads -latestTime > /dev/null 2>&1 || fail "-func beads"
[ -f postProcessing/beads/0.03/beads.dat ] && [ ! -d postProcessing/waterFront/0.03 ] || fail "-func beads ran other objects"
sphdemDictionary system/controlDict -entry functions/gate -set "{ type forces; }" > /dev/null
out=$(sphdemPostProcess -func gate 2>&1) && fail "a forces object was run from the written times"
grep -q "runs during isphDem only" <<< "$out" || fail "the forces refusal: $out"
out=$(sphdemPostProcess -func nosuch 2>&1) && fail "an unknown -func was accepted"
grep -q "waterFront" <<< "$out" || fail "an unknown -func does not list the valid ones: $out"
echo "sphdemPostProcess: $count function objects' files reproduced byte for byte; -func and refusals as expected"
