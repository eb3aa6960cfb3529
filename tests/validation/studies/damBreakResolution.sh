#!/bin/bash
# Dam-break front error against wall time: spacings a/10, a/20, a/40 with two pressure solvers
# (PCG with incomplete Cholesky, PCG with BoomerAMG), run to t = 0.2 s (T = 3.7). Prints a Markdown
# table; users pick a resolution from it. Run after ./Allwmake.
. "$(dirname "$0")/studySetup.sh"
a=0.05715
echo "| spacing | water particles | solver | steps | front error, unshifted max / rms (%) | best shift dT | shifted max / rms (%) | wall time (s) | pressure solve (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in 10 20 40; do
    for pre in DIC BoomerAMG; do
        c="$work/a${n}_$pre"
        cp -r "$project/tutorials/damBreak" "$c"
        cd "$c"
        ./Allclean > /dev/null
        bin="$project/platforms/bin"
        "$bin/sphdemDictionary" system/createParticlesDict -entry spacing -set "$(awk -v a="$a" -v n="$n" "BEGIN{printf \"%.8g\", a / n}")"
        "$bin/sphdemDictionary" system/controlDict -entry endTime -set 0.2
        "$bin/sphdemDictionary" system/fvSolution -entry solvers/p/preconditioner -set "$pre"
        "$bin/createParticles" > log.createParticles 2>&1
        start=$(date +%s.%N)
        "$bin/isphDem" > log.isphDem 2>&1 || { echo "| a/$n | | $pre | failed | | | | | |"; continue; }
        wall=$(awk -v s="$start" -v e="$(date +%s.%N)" "BEGIN{print e - s}")
        front=$(/usr/bin/python3 postProcess.py . | grep '^front')
        un=$(echo "$front" | sed -E 's/.*unshifted max ([0-9.]+)% rms ([0-9.]+)%.*/\1 \/ \2/')
        shift=$(echo "$front" | sed -E 's/.*dT = ([-+0-9.]+).*/\1/')
        sh=$(echo "$front" | sed -E 's/.*dT = [-+0-9.]+: max ([0-9.]+)% rms ([0-9.]+)%.*/\1 \/ \2/')
        solve=$(grep 'pressure solve' log.isphDem | tail -1 | awk '{print $3}')
        particles=$(grep '^Set water' log.createParticles | awk '{print $3}')
        echo "| a/$n | $particles | PCG($pre) | $(grep -c '^Time' log.isphDem) | $un | $shift | $sh | $(printf %.1f "$wall") | $solve |"
    done
done
