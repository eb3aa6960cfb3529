"""Gate collapse (Sun, Sakai & Yamada 2013): from the VTK series of every run of a case (the
case itself, and fine/ if Allrun made it; 2D, or 3D with y up, gateCollapse3D), writes
postProcessing/gateCollapse/
    fronts_<run>.csv     t, water front, bead front [m], beads above the water, airborne ones,
                         the share of the water's mass at the porosity floor
    fronts.png           both fronts against t for every run
    snapshot_<t>.png     water (blue) and beads (brown) at t = 0.1, 0.2, 0.3, 0.5, 1.0 s
    convergence.csv      per run: spacing, particles, grains, steps and wall time of the whole
                         run, largest front differences to the finest run over the time both
                         reached
The fronts come from the solver's front function objects (system/controlDict): the far edge of
the farthest bin (two spacings, or two bead diameters, wide) that holds at least 3 particles of the
phase, so one splashed droplet or a bead bouncing ahead does not stand for it. A bead is above
the water when its centre stands more than 2 d above the highest water particle of its bin (or
its bin holds no water); airborne ones among them touch nothing (nContacts 0): the paper's
defect, beads scattered near the surface.
With --check it exits non-zero if the run is not complete or airborne beads above the water exceed
1% of the beads at any write time."""
import os
import re
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np  # noqa: E402
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import sphdemPost  # noqa: E402

here = Path(__file__).resolve().parent
args = [a for a in sys.argv[1:] if not a.startswith("-")]
case = Path(args[0]) if args else here
check = "--check" in sys.argv
out = case / "postProcessing" / "gateCollapse"
d = 2.7e-3
snapshot_times = (0.1, 0.2, 0.3, 0.5, 1.0)


def above_water(water_x, bead_x, contacts, width):
    """Beads more than 2 d above the local water surface, and those of them touching nothing."""
    wb = np.floor(water_x[:, 0] / width).astype(int)
    top = {}
    for b, y in zip(wb, water_x[:, 1]):
        top[b] = max(top.get(b, -np.inf), y)
    bb = np.floor(bead_x[:, 0] / width).astype(int)
    surface = np.array([top.get(b, -np.inf) for b in bb])
    above = bead_x[:, 1] > surface + 2 * d
    return int(above.sum()), int((above & (contacts == 0)).sum())


def tank(case_dir):
    """Length and height of the tank: the `max` corner of createParticlesDict's tank region."""
    text = (case_dir / "system" / "createParticlesDict").read_text()
    corner = re.search(r"^\s*tank\b.*?\bmax\s+\(\s*([0-9.eE+-]+)\s+([0-9.eE+-]+)", text, re.M | re.S)
    if not corner:
        sys.exit(f"{case_dir / 'system' / 'createParticlesDict'}: expected a region 'tank' whose geometry's max starts "
                 "with two numbers (length height)")
    return float(corner.group(1)), float(corner.group(2))


def spacing(case_dir):
    text = (case_dir / "system" / "createParticlesDict").read_text()
    return float(re.search(r"^spacing\s+([0-9.eE+-]+)", text, re.M).group(1))


def run_cost(case_dir):
    """Steps and wall time from the solver's log."""
    log = (case_dir / "log.isphDem").read_text()
    steps = len(re.findall(r"^Time = ", log, re.M))
    times = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", log)
    return steps, float(times[-1][1]) if times else float("nan")


def analyse(case_dir):
    dx = spacing(case_dir)
    water = list(sphdemPost.series(case_dir, "water"))
    beads = dict(sphdemPost.series(case_dir, "beads"))
    # The fronts as the solver's front function objects measured them at the write times.
    fronts = {name: sphdemPost.function_object(case_dir, name) for name in ("waterFront", "beadFront", "porosity")}
    rows, frames = [], {}
    for t, w in water:
        b = beads[min(beads, key=lambda s: abs(s - t))]
        contacts = b.get("nContacts", np.ones(len(b["position"])))
        n_above, n_airborne = above_water(w["position"], b["position"], contacts, 2 * dx)
        at = {name: np.flatnonzero(np.abs(f["Time"] - t) < 1e-9) for name, f in fronts.items()}
        if any(len(k) == 0 for k in at.values()):
            continue  # the start time: no step taken, nothing measured
        rows.append((t, fronts["waterFront"]["front"][at["waterFront"][0]], fronts["beadFront"]["front"][at["beadFront"][0]], n_above, n_airborne,
                     fronts["porosity"]["atFloorMassFraction"][at["porosity"][0]]))
        for ts in snapshot_times:
            if abs(t - ts) < 1e-6:
                frames[ts] = (w["position"], b["position"])
    return dx, np.array(rows), frames, len(water[-1][1]["position"]), len(b["position"])


length, height = tank(case)
runs = [("base", case)] + ([("fine", case / "fine")] if (case / "fine" / "log.isphDem").exists() else [])
results = {}
for name, case_dir in runs:
    dx, rows, frames, n_water, n_beads = analyse(case_dir)
    results[name] = (dx, rows, frames, n_water, n_beads, *run_cost(case_dir))
    sphdemPost.write_csv(out / f"fronts_{name}.csv", "t,waterFront,beadFront,beadsAboveWater,airborneAboveWater,waterAtPorosityFloor",
                         [rows[:, i] for i in range(6)],
                         f"sphdem gateCollapse, water spacing {dx} m: fronts [m] (bins of 2 spacings / 2 d with >= 3 particles)")

fig, ax = plt.subplots(figsize=(7, 4.5))
for name, (dx, rows, *_rest) in results.items():
    style = "-" if name == "base" else "--"
    ax.plot(rows[:, 0], rows[:, 1], "b" + style, label=f"water front, {1e3 * dx:g} mm")
    ax.plot(rows[:, 0], rows[:, 2], color="saddlebrown", linestyle=style, label=f"bead front, {1e3 * dx:g} mm")
ax.axhline(length, color="grey", lw=0.8)
ax.set_xlabel("t [s]"); ax.set_ylabel("front x [m]"); ax.legend(); ax.grid(alpha=0.3)
ax.set_title("Gate collapse: water and glass beads (d = 2.7 mm)")
fig.tight_layout(); fig.savefig(out / "fronts.png", dpi=120); plt.close(fig)

dx, rows, frames, *_ = results["base"]
for ts, (xw, xb) in sorted(frames.items()):
    fig, ax = plt.subplots(figsize=(8, 3.6))
    ax.scatter(xw[:, 0], xw[:, 1], s=1.5, color="tab:blue", label="water", linewidths=0)
    ax.scatter(xb[:, 0], xb[:, 1], s=1.5, color="saddlebrown", label="beads", linewidths=0)
    margin = length / 60
    ax.set_xlim(-margin, length + margin); ax.set_ylim(-margin, 0.78 * height + margin); ax.set_aspect("equal")
    ax.set_title(f"t = {ts:g} s"); ax.legend(loc="upper right", markerscale=6)
    ax.set_xlabel("x [m]"); ax.set_ylabel("y [m]")
    fig.tight_layout(); fig.savefig(out / f"snapshot_{ts:g}.png", dpi=120); plt.close(fig)

finest = results[runs[-1][0]][1]
table = []
common = min(r[1][-1, 0] for r in results.values())  # the fine run stops at 0.3 s
for name, (run_dx, run_rows, _frames, n_water, n_beads, steps, wall) in results.items():
    shared = run_rows[run_rows[:, 0] <= common + 1e-9]
    t = shared[:, 0]
    dw = np.max(np.abs(shared[:, 1] - np.interp(t, finest[:, 0], finest[:, 1])))
    db = np.max(np.abs(shared[:, 2] - np.interp(t, finest[:, 0], finest[:, 2])))
    table.append((run_dx, n_water, n_beads, steps, wall, dw, db))
    print(f"{name}: spacing {1e3 * run_dx:g} mm, {n_water} water, {n_beads} beads, {steps} steps and {wall:.0f} s wall "
          f"to {run_rows[-1, 0]:g} s; up to {common:g} s the largest front differences to the finest run: water "
          f"{1e3 * dw:.1f} mm, beads {1e3 * db:.1f} mm; beads above the water: max {int(run_rows[:, 3].max())}, "
          f"airborne max {int(run_rows[:, 4].max())}; water at the porosity floor: max {100 * run_rows[:, 5].max():.2f}% of its mass")
sphdemPost.write_csv(out / "convergence.csv", "spacing,water,beads,steps,wallTime,waterFrontDiff,beadFrontDiff",
                     [np.array(c) for c in zip(*table)], "sphdem gateCollapse: cost and front differences [m] to the finest run")
sphdemPost.record(case, "airborne beads above the water", rows[:, 4].max() / results["base"][4], 0.01, "relative")
sphdemPost.record(case, "beads above the water", rows[:, 3].max() / results["base"][4], None, "relative")
sphdemPost.record(case, "water at the porosity floor", rows[:, 5].max(), None, "relative")
print("base run: t [s]   water front [m]   bead front [m]   beads above water   airborne   water at the floor [%]")
for r in rows:
    print(f"{r[0]:5.2f}   {r[1]:15.3f}   {r[2]:14.3f}   {int(r[3]):17d}   {int(r[4]):8d}   {100 * r[5]:22.2f}")

if check:
    if rows[-1, 0] < 1 - 1e-6:
        sys.exit(f"the run stopped at t = {rows[-1, 0]} s, before 1 s")
    if rows[:, 4].max() > 0.01 * results["base"][4]:
        sys.exit(f"up to {int(rows[:, 4].max())} airborne beads above the water: more than 1% of the beads")
