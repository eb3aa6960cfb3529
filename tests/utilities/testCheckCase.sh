#!/bin/bash
# testCheckCase.sh <project dir>: checkCase on every tutorial prints the particle counts that
# createParticles makes (run apart, on a copy), a stable step with its limit, and leaves the
# tutorial as it was; a case with overlapping fluid regions is refused, naming them.
project=$1
. "$(dirname "$0")/../common/ShellTestFunctions"
. "$project/etc/bashrc"
export OMP_NUM_THREADS=1
n=0
for tutorial in "$project"/tutorials/*/; do
    name=$(basename "$tutorial")
    [ -f "$tutorial/system/createParticlesDict" ] || continue
    cp -r "$tutorial" "$work/$name"
    (cd "$work/$name" && ./Allclean > /dev/null 2>&1)
    before=$(cd "$work/$name" && find . -type f -exec md5sum {} + | sort)
    checkCase -case "$work/$name" > "$work/$name.check" 2>&1 || fail "checkCase $name: $(tail -5 "$work/$name.check")"
    [ "$(cd "$work/$name" && find . -type f -exec md5sum {} + | sort)" = "$before" ] || fail "checkCase $name wrote into the case"
    grep -q "the stable step: .* s, limited by" "$work/$name.check" || fail "checkCase $name reports no stable step"
    cp -r "$work/$name" "$work/$name.made"
    createParticles -case "$work/$name.made" > "$work/$name.made.log" 2>&1 || fail "createParticles $name"
    [ "$(grep '^Set ' "$work/$name.check")" = "$(grep '^Set ' "$work/$name.made.log")" ] \
        || fail "checkCase $name counts differ from createParticles': $(grep '^Set ' "$work/$name.check" "$work/$name.made.log")"
    n=$((n + 1))
done
[ "$n" -ge 6 ] || fail "only $n tutorials checked"

# Two fluid regions over one place: refused, naming them, with the case's own path.
cp -r "$project/tutorials/damBreak" "$work/overlap"
sphdemDictionary "$work/overlap/system/createParticlesDict" -entry regions/again \
    -set "{ kind fluid; set water; density 1000; geometry { type box; min (0 0); max (0.02 0.02); } }" > /dev/null
out=$(checkCase -case "$work/overlap" 2>&1) && fail "checkCase passed a case with overlapping fluid regions"
grep -q "$work/overlap/system/createParticlesDict:[0-9]*: the fluid regions 'water', 'again' of set 'water' overlap" <<< "$out" \
    || fail "the overlap's message: $out"
echo "checkCase: $n tutorials with createParticles' counts, the case untouched; overlapping regions refused"
