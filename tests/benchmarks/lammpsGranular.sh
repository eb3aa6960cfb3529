#!/bin/bash
# The DEM yardstick: LAMMPS (Debian package lammps) on the grains of benchmarkDem, a bed of
# n grains on a square (2D) or cubic (3D) lattice at spacing d = 2.7 mm, diameters d to 1.001 d,
# glass (2500 kg/m^3), in a box open at the top under gravity; Hookean contacts with history
# (gran/hooke/history: tangential spring and Coulomb friction 0.5) set to the same collision
# time 1e-4 s and restitution 0.5 (k_n = m_eff (pi^2 + ln^2 e) / t_c^2, gamma_n = 2 |ln e| / t_c,
# m_eff = m/2 between grains, m at the walls), the same step t_c / 50, 200 steps to start the
# bed settling, then the timed steps (1000, or 200 from 1e5 grains). Prints grain-steps/s.
# LAMMPS rebuilds its neighbour lists only when a grain has moved half its skin (0.1 d here).
# Usage: lammpsGranular.sh <2|3> <grain count> <MPI processes>
set -eu
dim=$1 n=$2 procs=$3
command -v lmp > /dev/null || { echo "lammpsGranular.sh: no lmp: install the Debian package lammps" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
read -r side L kn knw gn steps <<< "$(awk -v n="$n" -v dim="$dim" 'BEGIN {
    d = 2.7e-3; side = int(exp(log(n) / dim) + 0.5); pi = atan2(0, -1)
    m = 2500 * pi / 6 * d^3; e = 0.5; tc = 1e-4; l = log(e)
    kn = m / 2 * (pi^2 + l^2) / tc^2
    printf "%d %.10g %.10g %.10g %.10g %d\n", side, side * d, kn, 2 * kn, -2 * l / tc, (n >= 100000 ? 200 : 1000) }')"
if [ "$dim" = 2 ]; then
    geometry="dimension 2
boundary f f p
lattice sq 2.7e-3 origin 0.5 0.5 0.0
region box block 0 $L 0 1 -1.35e-3 1.35e-3 units box
region bed block 0 $L 0 $L -1.35e-3 1.35e-3 units box"
    gravity="0 -1 0"
    walls="fix floor all wall/gran hooke/history $knw NULL $gn NULL 0.5 1 yplane 0 NULL
fix sides all wall/gran hooke/history $knw NULL $gn NULL 0.5 1 xplane 0 $L
fix flat all enforce2d"
else
    geometry="dimension 3
boundary f f f
lattice sc 2.7e-3 origin 0.5 0.5 0.5
region box block 0 $L 0 $L 0 1 units box
region bed block 0 $L 0 $L 0 $L units box"
    gravity="0 0 -1"
    walls="fix floor all wall/gran hooke/history $knw NULL $gn NULL 0.5 1 zplane 0 NULL
fix sidesX all wall/gran hooke/history $knw NULL $gn NULL 0.5 1 xplane 0 $L
fix sidesY all wall/gran hooke/history $knw NULL $gn NULL 0.5 1 yplane 0 $L"
fi
cat > "$work/in.bed" <<EOF
units si
atom_style sphere
newton off
comm_modify vel yes
$geometry
create_box 1 box
create_atoms 1 region bed
variable diameter atom 2.7e-3*(1+0.001*random(0,1,12345))
set group all diameter v_diameter
set group all density 2500
pair_style gran/hooke/history $kn NULL $gn NULL 0.5 1
pair_coeff * *
timestep 2e-6
neighbor 2.7e-4 bin
neigh_modify delay 0 every 1 check yes
fix move all nve/sphere
fix weight all gravity 9.81 vector $gravity
$walls
thermo 100000
run 200
run $steps
EOF
mpirun --allow-run-as-root --oversubscribe -np "$procs" lmp -in "$work/in.bed" -log none > "$work/out" 2>&1 \
    || { tail -20 "$work/out" >&2; exit 1; }
atoms=$(grep -m1 -E "^Created [0-9]+ atoms" "$work/out" | awk '{print $2}')
loop=$(grep "^Loop time" "$work/out" | tail -1)
seconds=$(echo "$loop" | awk '{print $4}')
awk -v dim="$dim" -v atoms="$atoms" -v p="$procs" -v s="$seconds" -v steps="$steps" 'BEGIN {
    printf "LAMMPS %dD %8d grains  %d process(es): %6.2f M grain-steps/s  (gran/hooke/history, %d steps in %.2f s)\n",
           dim, atoms, p, atoms * steps / s / 1e6, steps, s }'
