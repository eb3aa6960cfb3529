"""Dam break (Martin & Moyce 1952): front position Z = z/a against T = t sqrt(2g/a) and residual
column height H = h/(2a) against tau = t sqrt(g/a), from the solver's function objects (front: the
farthest particle; column: a gauge at the left wall) and the VTK series (the volume), against the
measurements in data/. Writes postProcessing/damBreak/{front,residualHeight}.csv and damBreak.png, and prints the
front error for 1 <= T <= 3 unshifted and after the best constant time shift (SPH fronts lead these
data by a nearly constant Delta T of about 0.25, put down to the gate release; see README).
With --check it exits non-zero if the shifted front error exceeds 5% or the volume of the water
off the free surface (sum of m / rho) changes by more than 1%."""
import sys
from pathlib import Path

import os
# The sphdem tree: from RunFunctions (also for a copy of the tutorial elsewhere), else two levels up.
project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

here = Path(__file__).resolve().parent
case = Path(sys.argv[1]) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else here
a, g = 0.05715, 9.81
measuredFront = sphdemPost.function_object(case, "front")
measuredColumn = sphdemPost.function_object(case, "column")
times, front, height, volume = [], [], [], []
for t, water in sphdemPost.series(case, "water"):
    k = np.flatnonzero(np.abs(measuredFront["Time"] - t) < 1e-9)
    if len(k) == 0:
        continue  # the start time: no step taken, nothing measured
    times.append(t)
    front.append(measuredFront["max"][k[0]] / a)
    height.append(measuredColumn["height(0)"][k[0]] / (2 * a))
    # Volume of the water from its density: the particles off the free surface (there the kernel
    # is cut and m/rho overstates the volume a particle stands for).
    # (The start state, written by createParticles, has no solver fields yet.)
    if "freeSurface" not in water:
        volume.append(np.nan)
        continue
    bulk = water["freeSurface"] == 0
    volume.append(np.sum(water["mass"][bulk] / water["rho"][bulk]) / np.sum(water["mass"][bulk] / 1000.0))
times, front, height, volume = map(np.array, (times, front, height, volume))
T, tau = times * np.sqrt(2 * g / a), times * np.sqrt(g / a)
out = case / "postProcessing" / "damBreak"
sphdemPost.write_csv(out / "front.csv", "T,Z", [T, front], "sphdem damBreak: Z = max x / a, T = t sqrt(2 g / a)")
sphdemPost.write_csv(out / "residualHeight.csv", "tau,H", [tau, height], "sphdem damBreak: H = water level at the left wall (gauge at x = 1 mm) / (2a), tau = t sqrt(g / a)")

data = np.loadtxt(here / "data" / "martinMoyce1952_front.csv", delimiter=",", comments="#", skiprows=3)
window = (data[:, 0] >= 1) & (data[:, 0] <= 3)
Td, Zd = data[window, 0], data[window, 1]


def front_error(shift):
    return np.abs(np.interp(Td + shift, T, front) - Zd) / Zd


shifts = np.arange(-0.6, 0.6001, 0.005)
best = shifts[np.argmin([np.sqrt(np.mean(front_error(s) ** 2)) for s in shifts])]
unshifted, shifted = front_error(0.0), front_error(best)
residual = np.loadtxt(here / "data" / "martinMoyce1952_residualHeight.csv", delimiter=",", comments="#", skiprows=2)
inRange = residual[:, 0] <= tau.max()
heightError = np.abs(np.interp(residual[inRange, 0], tau, height) - residual[inRange, 1]) / residual[inRange, 1]
volumeChange = np.nanmax(np.abs(volume - 1))
print(f"front, 1 <= T <= 3: unshifted max {100 * unshifted.max():.1f}% rms {100 * np.sqrt(np.mean(unshifted ** 2)):.1f}%; "
      f"best shift dT = {best:+.3f}: max {100 * shifted.max():.1f}% rms {100 * np.sqrt(np.mean(shifted ** 2)):.1f}%")
print(f"residual height, tau <= {tau.max():.2f}: max error {100 * heightError.max():.1f}%, rms {100 * np.sqrt(np.mean(heightError ** 2)):.1f}%")
print(f"water volume (sum m/rho off the free surface): largest change {100 * volumeChange:.2f}%")

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
left.plot(T, front, "b-", label="sphdem")
left.plot(T - best, front, "b--", lw=0.8, label=f"sphdem, T shifted by {-best:+.2f}")
left.plot(data[:, 0], data[:, 1], "ko", ms=4, label="Martin & Moyce 1952")
left.set_xlabel("T = t sqrt(2g/a) [-]"); left.set_ylabel("Z = z/a [-]"); left.set_xlim(0, 4); left.set_ylim(1, 5); left.legend()
right.plot(tau, height, "b-", label="sphdem")
right.plot(residual[:, 0], residual[:, 1], "ko", ms=4, label="Martin & Moyce 1952")
right.set_xlabel("tau = t sqrt(g/a) [-]"); right.set_ylabel("H = h/(2a) [-]"); right.legend()
fig.tight_layout(); fig.savefig(out / "damBreak.png", dpi=100)

rms = lambda e: np.sqrt(np.mean(e ** 2))
sphdemPost.record(case, "front max shifted", shifted.max(), 0.05, "relative")
sphdemPost.record(case, "front rms shifted", rms(shifted), None, "relative")
sphdemPost.record(case, "front max unshifted", unshifted.max(), None, "relative")
sphdemPost.record(case, "front rms unshifted", rms(unshifted), None, "relative")
sphdemPost.record(case, "best shift dT", best, None, "T")
sphdemPost.record(case, "residual height rms", rms(heightError), None, "relative")
sphdemPost.record(case, "volume change", volumeChange, 0.01, "relative")
if "--check" in sys.argv:
    failures = []
    if shifted.max() > 0.05: failures.append(f"shifted front error {100 * shifted.max():.1f}% > 5%")
    if volumeChange > 0.01: failures.append(f"volume change {100 * volumeChange:.2f}% > 1%")
    if failures: sys.exit("validation bounds broken: " + "; ".join(failures))
