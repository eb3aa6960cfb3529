#!/bin/bash
# The pressure solver's tolerance against the discretisation error (issue 25): the Martin & Moyce
# dam break at a/40 to T = 4.24 (its front against the run at 1e-10, in units of a, beside the
# front's own discretisation error, a/40 against a/80: about 0.02 a; the water's energy at the
# end) and the still tank after 1 s (pressure L2 error, max |U|), with the mean PCG(GAMG)
# iterations per solve and the pressure solve's seconds. Each tolerance's two runs go side by side
# on one thread each. Prints a Markdown table; run from anywhere after ./Allwmake.
. "$(dirname "$0")/studySetup.sh"
export OMP_NUM_THREADS=1
run() {  # run CASE-COPY TOLERANCE [controlDict entry value]...
    local dir=$work/$1 tolerance=$2
    shift 2
    cd "$dir" && ./Allclean > /dev/null
    sphdemDictionary system/fvSolution -entry solvers/p/tolerance -set "$tolerance" > /dev/null
    while [ $# -gt 0 ]; do sphdemDictionary system/controlDict -entry "$1" -set "$2" > /dev/null; shift 2; done
    createParticles > log.createParticles 2>&1 && isphDem > log.isphDem 2>&1
}
solve() {  # the mean iterations per solve and the pressure solve's seconds of a log
    echo "$(grep -o 'No Iterations [0-9]*' "$1" | awk '{s += $3} END {printf "%.1f", s / NR}') | $(awk '/pressure solve/ {print $3}' "$1")"
}
echo "| tolerance | dam break: front against 1e-10 (rms, max; a) | energy at the end (J/m) | iterations per solve | solve (s) | still tank: pressure L2 (% of rho g H) | max U (% of sqrt(gH)) | iterations | solve (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
for tolerance in 1e-10 1e-8 1e-6 1e-5 1e-4; do
    cp -r "$project/tutorials/damBreak" "$work/damBreak$tolerance"
    cp -r "$project/tutorials/hydrostaticTank" "$work/tank$tolerance"
    run "damBreak$tolerance" "$tolerance" endTime 0.2288 writeInterval 0.02 &
    run "tank$tolerance" "$tolerance" &
    wait
    front=$(/usr/bin/python3 "$project/tests/validation/studies/frontDifference.py" "$work/damBreak1e-10" "$work/damBreak$tolerance")
    tank=$(cd "$work/tank$tolerance" && /usr/bin/python3 postProcess.py . | sed -nE 's/.*error ([0-9.]+)%.*U\| ([0-9.]+)%.*/\1 | \2/p')
    echo "| $tolerance | $front | $(solve "$work/damBreak$tolerance/log.isphDem") | $tank | $(solve "$work/tank$tolerance/log.isphDem") |"
done
