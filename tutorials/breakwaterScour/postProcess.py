"""Breakwater scour: what the run measured, as tables and figures in postProcessing/breakwaterScour/.
  overflow.csv   t, the water levels of the three gauges, the inflow and tail-weir discharges
                 [m^2/s], the caisson's horizontal force (water, gravel, total) [N/m] and the
                 deepest scour [m] with its x, per write time (levels, forces and the inflow
                 averaged over the 0.1 s before it, as the ISPH pressure on a wall scatters from
                 step to step; the inflow is the buffer's velocity times its depth, the outflow
                 the outlet's mass over 0.5 s, as particles leave a few at a time)
  overflow.png   those against time, with the quasi-static estimates (the hydrostatic push of
                 the gauges' sea and harbour levels on the caisson, critical flow over the crown)
  snapshots.png  the water (by speed) and the gravel at four times
and a summary on the standard output. The scour profiles themselves (profiles.csv, maxScour.csv,
scourProfile.png) are scourProfile's, in postProcessing/scourProfile/."""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out = case / "postProcessing" / "breakwaterScour"
out.mkdir(parents=True, exist_ok=True)
rho, g = 1000.0, 9.81
sea, harbour, crown, base = 0.37, 0.13, 0.32, 0.072  # [m] levels, the caisson's crown and its base on the mound
window, rate_window = 0.1, 0.5  # [s] averaging windows of the levels, forces and inflow, and of the outflow



def push(sea_level, harbour_level):
    """The quasi-static force [N/m]: the caisson's two faces under the hydrostatic pressure of the
    two levels (the overflowing layer above the crown pushes on no face)."""
    return 0.5 * rho * g * ((sea_level - base) ** 2 - (sea_level - crown) ** 2 - (harbour_level - base) ** 2)


# Critical flow on the crown with the head above it: the most a broad crest passes.
q_critical = np.sqrt(g) * (2 * (sea - crown) / 3) ** 1.5

# Mass in and out against time, from the log's running totals.
totals = sphdemPost.open_boundaries(case)
inflow, outflow = totals["sea"], totals["tail"]

levels = sphdemPost.function_object(case, "levels")
force = sphdemPost.function_object(case, "caissonForce")
scour = np.atleast_2d(np.loadtxt(case / "postProcessing" / "scourProfile" / "maxScour.csv", delimiter=",", comments="#", skiprows=2))
times = scour[:, 0]


def before(t, series_t, values):
    """The mean of values over the window before t (the value at t at the first time)."""
    sel = (series_t > t - window - 1e-9) & (series_t <= t + 1e-9)
    return values[sel].mean() if sel.any() else np.nan


def rate(totals, t):
    """The outflow [m^2/s] over the rate window before t, from the outlet's running total."""
    if t < rate_window - 1e-9:
        return np.nan
    return (np.interp(t, totals[:, 0], totals[:, 1]) - np.interp(t - rate_window, totals[:, 0], totals[:, 1])) / (rate_window * rho)


rows = []
for t, depth, x_deepest in scour:
    rows.append([t] + [before(t, levels["Time"], levels[f"height({k})"]) for k in range(3)]
                + [sea * before(t, inflow[:, 0], inflow[:, 2]), rate(outflow, t)]
                + [before(t, force["Time"], force["pressure_x"] + force["viscous_x"]), before(t, force["Time"], force["grains_x"]),
                   before(t, force["Time"], force["total_x"]), depth, x_deepest])
table = np.array(rows)
header = ("t_s,sea_level_m,harbour_level_m,far_level_m,inflow_m2s,outflow_m2s,"
          "caisson_Fx_water_Nm,caisson_Fx_gravel_Nm,caisson_Fx_total_Nm,max_scour_m,max_scour_x_m")
sphdemPost.write_csv(out / "overflow.csv", header, table.T,
                     f"sphdem breakwaterScour: gauges at x = 0.4, 1.3, 1.65 m; levels, forces and inflow averaged over {window} s before t, outflow over {rate_window} s")

fig, axes = plt.subplots(4, 1, figsize=(8, 11), sharex=True)
ax = axes[0]
for k, label in enumerate(["sea (x = 0.4 m)", "harbour (x = 1.3 m)", "far end (x = 1.65 m)"]):
    ax.plot(levels["Time"], levels[f"height({k})"], lw=0.8, label=label)
ax.axhline(crown, color="k", ls=":", lw=0.8, label="crown")
ax.set_ylabel("water level [m]")
ax.legend(fontsize=8)
ax = axes[1]
ax.plot(table[:, 0], table[:, 4], "o-", ms=3, label="inflow (inlet)")
ax.plot(table[:, 0], table[:, 5], "s-", ms=3, label="over the tail weir (outlet)")
ax.axhline(q_critical, color="k", ls=":", lw=0.8, label="critical flow on the crown")
ax.set_ylabel("discharge [m$^2$/s]")
ax.legend(fontsize=8)
ax = axes[2]
ax.plot(force["Time"], force["total_x"], color="0.8", lw=0.5, label="total, every 0.01 s")
ax.plot(table[:, 0], table[:, 6], "o-", ms=3, label=f"water, {window} s mean")
ax.plot(table[:, 0], table[:, 7], "s-", ms=3, label=f"gravel, {window} s mean")
ax.plot(table[:, 0], push(table[:, 1], table[:, 2]), "k:", lw=0.8, label="hydrostatic, the gauges' sea and harbour levels")
ax.set_ylabel("caisson $F_x$ [N/m]")
ax.legend(fontsize=8)
ax = axes[3]
ax.plot(table[:, 0], 1000 * table[:, 9], "o-", ms=3)
ax.set_ylabel("deepest scour [mm]")
ax.set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(out / "overflow.png", dpi=100)

frames = list(sphdemPost.series(case, "water"))
gravel = dict(sphdemPost.series(case, "gravel"))
walls = [sphdemPost.latest(case, s)[1]["position"] for s in ("walls", "caisson")]
picks = [frames[int(round(k * (len(frames) - 1) / 3))] for k in range(4)]
fig, axes = plt.subplots(len(picks), 1, figsize=(11, 2.6 * len(picks)), sharex=True)
for ax, (t, water) in zip(axes, picks):
    flow = water["inlet"] == 0 if "inlet" in water else np.ones(len(water["mass"]), bool)
    speed = np.linalg.norm(water["U"], axis=1)
    sc = ax.scatter(water["position"][flow, 0], water["position"][flow, 1], c=speed[flow], s=2, cmap="Blues", vmin=0, vmax=2.5)
    for w in walls:
        ax.plot(w[:, 0], w[:, 1], ".", color="0.3", ms=1)
    grains = gravel[t]
    ax.scatter(grains["position"][:, 0], grains["position"][:, 1], s=4, color="darkorange")
    ax.set_aspect("equal")
    ax.set_ylim(-0.04, 0.45)
    ax.set_title(f"t = {t:g} s", fontsize=9)
    ax.set_ylabel("y [m]")
axes[-1].set_xlabel("x [m]")
fig.colorbar(sc, ax=axes, label="|U| [m/s]", shrink=0.6)
fig.savefig(out / "snapshots.png", dpi=100)

print(f"breakwaterScour: quasi-static push on the caisson at the start's levels {push(sea, harbour):.0f} N/m; "
      f"critical flow on the crown {q_critical:.4f} m^2/s")
print(f"{'t [s]':>6} {'sea [m]':>8} {'harbour':>8} {'far end':>8} {'q in':>8} {'q out':>8} {'Fx water':>9} {'Fx gravel':>9} {'scour [mm]':>10} {'at x [m]':>8}")
step = max(1, len(table) // 10)
for r in list(table[::step]) + ([table[-1]] if (len(table) - 1) % step else []):
    print(f"{r[0]:6.2f} {r[1]:8.4f} {r[2]:8.4f} {r[3]:8.4f} {r[4]:8.4f} {r[5]:8.4f} {r[6]:9.1f} {r[7]:9.1f} {1000 * r[9]:10.1f} {r[10]:8.3f}")
late = table[:, 0] >= 0.5 * table[-1, 0] - 1e-9
if late.sum() > 1:
    mean = np.nanmean(table[late], axis=0)
    print(f"over t = {table[late, 0][0]:g}-{table[-1, 0]:g} s: sea {mean[1]:.4f} m, harbour {mean[2]:.4f} m, inflow {mean[4]:.4f} "
          f"and outflow {mean[5]:.4f} m^2/s ({mean[5] / q_critical:.2f} of critical flow on the crown), caisson Fx {mean[6]:.0f} N/m "
          f"({100 * (mean[6] / push(mean[1], mean[2]) - 1):+.0f}% of the quasi-static push of those levels), deepest scour {1000 * mean[9]:.1f} mm on average, "
          f"{1000 * table[late, 9].max():.1f} mm at most")
    # The water's force on the caisson as sampled (every 0.01 s, unfiltered): its scatter is the
    # standard deviation of the samples about their running mean over 0.1 s, relative to the
    # mean, over the same steady second half.
    sampled = force["Time"] >= table[late, 0][0] - 1e-9
    ts, fx = force["Time"][sampled], (force["pressure_x"] + force["viscous_x"])[sampled]
    if ts[-1] - ts[0] > 3 * window:
        scatter = sphdemPost.scatter(ts, fx, window) / np.mean(fx)
        jump = np.max(np.abs(np.diff(fx))) / np.mean(fx)
        print(f"caisson Fx (water) as sampled every {np.median(np.diff(ts)):.2g} s over the same time: scatter {100 * scatter:.1f}% of its mean "
              f"about its running mean over {window:g} s, largest jump between two samples {100 * jump:.1f}%")
        sphdemPost.record(case, "caisson force scatter", scatter, 0.10, "relative")
