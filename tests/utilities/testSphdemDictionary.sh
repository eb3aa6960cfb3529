#!/bin/bash
# sphdemDictionary -entry/-value/-set/-add/-remove on a scratch case: edits keep comments, a bad
# edit leaves the file untouched, and OpenFOAM's foamDictionary (when installed) reads the result.
set -u
tool="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/system"
file="$dir/system/fvSolution"
cat > "$file" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
// the pressure solver
solvers
{
    p { solver PCG; tolerance 1e-6; }   // keep this comment
}
DICT
fail() { echo "FAIL: $*"; exit 1; }
check() { [ "$("$tool" "$file" -entry "$1" -value)" = "$2" ] || fail "$1 is '$("$tool" "$file" -entry "$1" -value)', expected '$2'"; }

check solvers/p/tolerance 1e-6
"$tool" "$file" -entry solvers/p/tolerance -set 1e-8 || fail "-set"
check solvers/p/tolerance 1e-8
grep -q "keep this comment" "$file" || fail "-set lost a comment"
"$tool" "$file" -entry solvers/p/maxIter -add 200 || fail "-add"
check solvers/p/maxIter 200
"$tool" "$file" -entry ISPH/densityRelaxation -set 0.01 || fail "-set of a new sub-dictionary"
check ISPH.densityRelaxation 0.01
"$tool" "$file" -entry solvers/p/solver -remove || fail "-remove"
"$tool" "$file" -entry solvers/p/solver -value > /dev/null 2>&1 && fail "removed entry still there"
before=$(md5sum < "$file")
"$tool" "$file" -entry solvers/p/tolerance -set "(1 2" > /dev/null 2>&1 && fail "an unbalanced value was accepted"
[ "$(md5sum < "$file")" = "$before" ] || fail "a refused edit changed the file"
"$tool" "$file" -entry nope -value > /dev/null 2>&1 && fail "a missing entry must be an error"
# A value over a whole sub-dictionary is refused (it replaced 'functions' with '3' silently).
out=$("$tool" "$file" -entry solvers/p -set 3 2>&1) && fail "-set of a value over a sub-dictionary was accepted"
grep -q "is a sub-dictionary" <<< "$out" || fail "-set over a sub-dictionary: $out"
[ "$(md5sum < "$file")" = "$before" ] || fail "a refused -set over a sub-dictionary changed the file"
"$tool" -help | grep -q -- "-remove" || fail "-help does not list -remove"
if command -v foamDictionary > /dev/null; then
    export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
    [ "$(foamDictionary -entry solvers/p/maxIter -value "$file" 2>/dev/null)" = "200" ] || fail "foamDictionary cannot read the edited file"
fi
echo "sphdemDictionary editing: all checks passed"
