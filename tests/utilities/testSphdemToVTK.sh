#!/bin/bash
# sphdemToVTK on a small still tank that isphDem ran for three write times: -latestTime with
# -fields writes only those fields (read back with VTK's reader) and keeps the series' other
# entries; -time picks by value and range; bad names are refused listing the valid ones, with the
# files untouched. Also the ParaView state isphDem writes, VTK/<case>.py: valid Python that opens
# the case's series.
set -u
createParticles=$1 isphDem=$2 sphdemToVTK=$3 python=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
case="$dir/tank"
mkdir -p "$case/system" "$case/constant"
header() { echo "FoamFile { version 2.0; format ascii; class dictionary; object $1; }"; }
{ header controlDict; cat <<'DICT'
application isphDem; startFrom startTime; startTime 0; stopAt endTime; endTime 0.003; deltaT 1e-3;
adjustTimeStep no; writeControl timeStep; writeInterval 1; writeFormat ascii;
DICT
} > "$case/system/controlDict"
{ header fvSolution; echo 'solvers { p { solver PCG; preconditioner diagonal; tolerance 1e-10; } }'; } > "$case/system/fvSolution"
{ header createParticlesDict; cat <<'DICT'
dimension 2; spacing 0.01;
regions
{
    water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.1 0.1); } hydrostatic { freeSurface 0.1; } }
    walls { kind wall; geometry { type box; min (0 0); max (0.1 0.15); } open (yMax); }
}
DICT
} > "$case/system/createParticlesDict"
{ header transportProperties; echo 'rho 1000; nu 1e-6;'; } > "$case/constant/transportProperties"
{ header g; echo 'dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);'; } > "$case/constant/g"
fail() { echo "FAIL: $*"; exit 1; }
"$createParticles" -case "$case" > "$dir/log.createParticles" 2>&1 || { cat "$dir/log.createParticles"; fail "createParticles"; }
"$isphDem" -case "$case" > "$dir/log.isphDem" 2>&1 || { tail -20 "$dir/log.isphDem"; fail "isphDem"; }
[ "$(grep -c DataSet "$case/VTK/water.pvd")" = 4 ] || fail "isphDem should have written 4 water times"
state="$case/VTK/tank.py"
[ -f "$state" ] || fail "isphDem wrote no ParaView state VTK/tank.py"
"$python" -m py_compile "$state" || fail "VTK/tank.py is not valid Python"
for s in water walls; do grep -q "'$s.pvd'" "$state" || fail "VTK/tank.py does not open $s.pvd"; done

"$sphdemToVTK" -case "$case" -latestTime -fields '(p)' > "$dir/log.1" 2>&1 || { cat "$dir/log.1"; fail "-latestTime -fields (p)"; }
[ "$(grep -c DataSet "$case/VTK/water.pvd")" = 4 ] || fail "the series lost or duplicated entries"
latest=$(grep -o 'file="[^"]*"' "$case/VTK/water.pvd" | tail -1 | cut -d'"' -f2)
"$python" - "$case/VTK/$latest" <<'PY' || fail "the rewritten latest time holds other fields than p"
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
names = {r.GetOutput().GetPointData().GetArrayName(i) for i in range(r.GetOutput().GetPointData().GetNumberOfArrays())}
assert names == {"p"}, names
assert r.GetOutput().GetNumberOfPoints() == 100, r.GetOutput().GetNumberOfPoints()
PY
rm -rf "$case/VTK"
"$sphdemToVTK" -case "$case" -time '0,0.002:' > "$dir/log.2" 2>&1 || { cat "$dir/log.2"; fail "-time 0,0.002:"; }
[ "$(grep -c DataSet "$case/VTK/water.pvd")" = 3 ] || fail "-time 0,0.002: should select 0, 0.002 and 0.003"
grep -q 'timestep="0.001"' "$case/VTK/water.pvd" && fail "-time selected 0.001"

before=$(md5sum "$case/VTK/water.pvd")
"$sphdemToVTK" -case "$case" -fields '(P)' > "$dir/log.3" 2>&1 && fail "an unknown field was accepted"
grep -q "did you mean 'p'" "$dir/log.3" || { cat "$dir/log.3"; fail "the unknown field's message does not suggest p"; }
"$sphdemToVTK" -case "$case" -sets '(beads)' > "$dir/log.4" 2>&1 && fail "an unknown set was accepted"
grep -q "(walls water)" "$dir/log.4" || { cat "$dir/log.4"; fail "the unknown set's message does not list the sets"; }
"$sphdemToVTK" -case "$case" -time 5 > "$dir/log.5" 2>&1 && fail "a time with no directory was accepted"
[ "$(md5sum "$case/VTK/water.pvd")" = "$before" ] || fail "a refused conversion changed the series"
"$sphdemToVTK" -help | grep -q -- "-latestTime" || fail "-help does not list -latestTime"

echo "sphdemToVTK: all checks passed"
