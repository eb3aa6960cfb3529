"""Porous dam break (Liu et al. 1999): the free surface of each run (this case and the folders
named after a closure, e.g. Ergun/) against the measured one at every measured time. The
surface comes from the waterLevel gauges of system/controlDict (every 5 mm along the tank, from
the floor), linearly interpolated to the measured x; inside the dam the pore water fills the
gauges' kernel, so there they read the phreatic surface. Writes postProcessing/porousDamBreak/{rms.csv,profiles_<closure>.csv}
and porousDamBreak.png (a panel per time), and prints the RMS error in metres per time."""
import os
import re
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sphdemPost

here = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent
data = np.loadtxt(here / "data" / "liu1999_porousDamBreak_h0.24.csv", delimiter=",", comments="#", skiprows=4)  # 3 comment lines, 1 header
times = sorted(set(np.round(data[:, 0], 2)))


def closure_of(case):
    text = (case / "constant" / "porosityProperties").read_text()
    return re.search(r"^resistanceModel\s+(\w+);", text, re.M).group(1)


gauge_x = np.linspace(0.0025, 0.8895, 178)  # the waterLevel gauges of system/controlDict


def surfaces(case):
    """The free surface the gauges read at each write time: {t: height at gauge_x} (a dry gauge: 0)."""
    fo = sphdemPost.function_object(case, "surface")
    heights = np.nan_to_num(np.column_stack([fo[f"height({k})"] for k in range(len(gauge_x))]))
    return dict(zip(fo["Time"], heights))


runs = [here] + sorted(p.parent.parent for p in here.glob("*/constant/porosityProperties"))
results = {}
for case in runs:
    name = closure_of(case)
    snapshots = surfaces(case)
    rms, rows = [], []
    for t in times:
        tm = min(snapshots, key=lambda s: abs(s - t))
        measured = data[np.abs(data[:, 0] - t) < 1e-6]
        if abs(tm - t) > 1e-3:  # not measured (the start time: no step taken yet)
            rms.append(np.nan)
            continue
        eta = np.interp(measured[:, 1], gauge_x, snapshots[tm])
        rms.append(np.sqrt(np.mean((eta - measured[:, 2]) ** 2)))
        rows += [(t, xm, em, e) for xm, em, e in zip(measured[:, 1], measured[:, 2], eta)]
    results[name] = (case, snapshots, np.array(rms))
    r = np.array(rows)
    sphdemPost.write_csv(here / "postProcessing" / "porousDamBreak" / f"profiles_{name}.csv", "t,x,eta_measured,eta_sphdem",
                         [r[:, k] for k in range(4)], f"porousDamBreak ({name}): free surface [m] at the measured x, Liu et al. 1999")
names = list(results)
sphdemPost.write_csv(here / "postProcessing" / "porousDamBreak" / "rms.csv", "t," + ",".join(f"rms_{n}" for n in names),
                     [np.array(times)] + [results[n][2] for n in names],
                     "porousDamBreak: RMS error [m] of the free surface against Liu et al. (1999) per measured time")
print("t [s]  " + "  ".join(f"RMS {n} [m]" for n in names))
for k, t in enumerate(times):
    print(f"{t:5.2f}  " + "  ".join(f"{results[n][2][k]:.4f}" + " " * (len(n) + 4) for n in names))
for n in names:
    later = np.array(times) > 0
    print(f"{n}: mean RMS over t > 0: {np.nanmean(results[n][2][later]):.4f} m")

fig, axes = plt.subplots(4, 3, figsize=(13, 11), sharex=True, sharey=True)
for ax, t in zip(axes.flat, times):
    measured = data[np.abs(data[:, 0] - t) < 1e-6]
    ax.add_patch(plt.Rectangle((0.30, 0), 0.29, 0.37, color="0.85", zorder=0))
    for n in names:
        case, snapshots, _ = results[n]
        tm = min(snapshots, key=lambda s: abs(s - t))
        if abs(tm - t) > 1e-3:
            continue
        ax.plot(gauge_x, snapshots[tm], "-", lw=1.2, label=f"sphdem, {n}")
    ax.plot(measured[:, 1], measured[:, 2], "ko", ms=3, label="Liu et al. 1999")
    ax.set_title(f"t = {t:.1f} s", fontsize=9)
    ax.set_xlim(0, 0.892), ax.set_ylim(0, 0.3)
axes.flat[1].legend(fontsize=7)  # the first panel (t = 0) may lack the copies
for ax in axes[-1]:
    ax.set_xlabel("x [m]")
for ax in axes[:, 0]:
    ax.set_ylabel("free surface [m]")
fig.tight_layout()
fig.savefig(here / "postProcessing" / "porousDamBreak" / "porousDamBreak.png", dpi=100)
print(f"wrote {here / 'postProcessing' / 'porousDamBreak'}/ (the CSVs and porousDamBreak.png)")
