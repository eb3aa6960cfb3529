#!/bin/bash
# setup.sh <prefix>: Debian 12's ParaView (5.11) for the test that renders every tutorial's state
# script, next to python3-vtk9 (the tests' VTK readers), which python3-paraview conflicts with:
# paraview, xvfb and xauth from apt without recommends (as root), and python3-paraview (pvpython
# and ParaView's Python modules) unpacked into <prefix> instead of installed (apt-get download,
# dpkg -x). Prints the prefix on success; exits 1 (saying why) when ParaView cannot be set up.
set -u
prefix=$1
[ -x "$prefix/usr/bin/pvpython" ] && { echo "$prefix"; exit 0; }
have() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'ok installed'; }
missing=$(for p in paraview xvfb xauth; do have "$p" || echo "$p"; done | xargs)
if [ -n "$missing" ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "ParaView is not set up: run as root, or: sudo apt-get install -y --no-install-recommends $missing" >&2
        exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing > /dev/null || exit 1
fi
download=$(mktemp -d)
trap 'rm -rf "$download"' EXIT
chmod 777 "$download"  # apt-get download writes as the _apt user
(cd "$download" && apt-get download -qq python3-paraview > /dev/null) || { echo "apt-get download python3-paraview failed" >&2; exit 1; }
mkdir -p "$prefix" && dpkg -x "$download"/python3-paraview_*.deb "$prefix" || exit 1
[ -x "$prefix/usr/bin/pvpython" ] || { echo "python3-paraview holds no usr/bin/pvpython" >&2; exit 1; }
echo "$prefix"
