#!/bin/bash
# The densityRelaxation (alpha) sweep on the still tank: pressure noise (L2 error against
# rho g (H - y), in % of rho g H), bulk volume drift and the largest velocity after 1 s, for
# alpha = 0, 0.001, 0.01, 0.1, 1. Prints a Markdown table; run from anywhere after ./Allwmake.
. "$(dirname "$0")/studySetup.sh"
echo "| alpha | pressure L2 error (% of rho g H) | surface drift (dx) | max speed (% of sqrt(gH)) | bulk volume change (%) | steps | wall time (s) |"
echo "|---|---|---|---|---|---|---|"
for alpha in 0 0.001 0.01 0.1 1; do
    cp -r "$project/tutorials/hydrostaticTank" "$work/a$alpha"
    cd "$work/a$alpha"
    ./Allclean > /dev/null
    "$project/platforms/bin/sphdemDictionary" system/fvSolution -entry ISPH/densityRelaxation -set "$alpha"
    "$project/platforms/bin/createParticles" > log.createParticles 2>&1
    start=$(date +%s.%N)
    if "$project/platforms/bin/isphDem" > log.isphDem 2>&1; then
        wall=$(awk -v s="$start" -v e="$(date +%s.%N)" "BEGIN{print e - s}")
        result=$(/usr/bin/python3 postProcess.py . | sed -E 's/.*error ([0-9.]+)%.*drift ([0-9.]+) dx.*U\| ([0-9.]+)%.*/\1 | \2 | \3/')
        volume=$(/usr/bin/python3 -c "
import sys; sys.path.insert(0, '$project/utilities/postProcessing'); import sphdemPost, numpy as np
t, w = sphdemPost.latest('.', 'water'); b = w['freeSurface'] == 0
print('%.3f' % (100 * abs(np.sum(w['mass'][b] / w['rho'][b]) / np.sum(w['mass'][b] / 1000.0) - 1)))")
        echo "| $alpha | $result | $volume | $(grep -c '^Time' log.isphDem) | $(printf %.1f "$wall") |"
    else
        echo "| $alpha | failed: $(grep -A1 'FATAL' log.isphDem | tail -1 | cut -c1-80) | | | | | |"
    fi
done
