#!/bin/bash
# renderStates.sh <case dir> <screenshot dir>: every ParaView state script the case's runs wrote
# (VTK/<case>.py, sub-cases too) rendered by Debian 12's pvpython (SPHDEM_PARAVIEW_PREFIX: where
# tests/paraview/setup.sh unpacked it) under a virtual X server, one screenshot each.
set -u
case=$1 shots=$2
here=$(cd "$(dirname "$0")" && pwd)
prefix=${SPHDEM_PARAVIEW_PREFIX:?set by tests/Alltest (tests/paraview/setup.sh)}
mkdir -p "$shots"
found=0
while IFS= read -r state; do
    found=1
    name=$(basename "$case")$(dirname "${state#"$case"}" | sed 's|/VTK$||; s|/|_|g')
    # pvpython sometimes finds the virtual X server not ready ("bad X server connection"; about one
    # start in three while other tests run): a fresh server, up to five times.
    for attempt in 1 2 3 4 5; do
        if PYTHONPATH="$prefix/usr/lib/python3/dist-packages" xvfb-run -n $((100 + RANDOM % 5000)) -s "-screen 0 1024x768x24" \
            "$prefix/usr/bin/pvpython" --force-offscreen-rendering "$here/screenshot.py" "$state" "$shots/$name.png" > "$shots/$name.log" 2>&1; then
            break
        fi
        grep -q "bad X server connection" "$shots/$name.log" && [ "$attempt" -lt 5 ] && { sleep 1; continue; }
        echo "ParaView could not render $state:" >&2
        grep -v '^ *[0-9]* *0x' "$shots/$name.log" | tail -8 >&2
        exit 1
    done
    tail -1 "$shots/$name.log"
done < <(find "$case" -path '*/VTK/*.py' | sort)
[ "$found" = 1 ] || { echo "no ParaView state script in $case" >&2; exit 1; }
