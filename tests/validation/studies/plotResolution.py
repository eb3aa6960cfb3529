"""Front error against wall time from the Markdown table of damBreakResolution.sh (read from the
file given, or stdin): one line per pressure solver, a point per spacing; log-log PNG."""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

text = open(sys.argv[1]).read() if len(sys.argv) > 2 else sys.stdin.read()
out = sys.argv[-1]
runs = {}
for line in text.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) < 9 or not cells[0].startswith("a/") or cells[3] == "failed":
        continue
    shifted = float(cells[6].split("/")[1])  # rms after the best shift
    unshifted = float(cells[4].split("/")[1])
    runs.setdefault(cells[2], []).append((float(cells[7]), unshifted, shifted, cells[0]))
fig, ax = plt.subplots(figsize=(6, 4.5))
for solver, points in runs.items():
    points.sort()
    wall = [p[0] for p in points]
    line, = ax.loglog(wall, [p[2] for p in points], "o-", label=f"{solver}, best time shift")
    ax.loglog(wall, [p[1] for p in points], "s--", color=line.get_color(), alpha=0.6, label=f"{solver}, unshifted")
    for w, _, s, name in points:
        ax.annotate(name, (w, s), textcoords="offset points", xytext=(4, 4), fontsize=8)
ax.set_xlabel("wall time to t = 0.2 s [s] (2 threads)")
ax.set_ylabel("front error, rms over 1 <= T <= 3 [%]")
ax.set_title("Dam break (Martin & Moyce 1952): error against cost")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
