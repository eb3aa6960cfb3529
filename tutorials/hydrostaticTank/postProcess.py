"""Hydrostatic tank: pressure against p = rho g (H - y), the free-surface drift and the largest
velocity at the last time; writes postProcessing/hydrostaticTank/ (CSV) and a PNG. The pressure error
is the largest of its L2 over the write times from 0.1 s. With --check it exits non-zero when a
bound of the validation is broken: pressure L2 error 1.5% of rho g H with the default
(conservative) gradient and 2% with the corrected one (it keeps p = 0 on the top layer, half a
spacing below the surface), surface drift 0.5 dx, velocity 1% of sqrt(g H) with the corrected
gradient (consistent for linear fields: still water is an exact state) and 5% with the
conservative one (zero-order inconsistent on a disordered or cut support: the square lattice
rearranges by a fraction of a spacing under pressure, measured 2.7-3.2%; the bound still catches a
blow-up or a doubling).
The function objects of system/controlDict, their median over the second half second (the
pressure waves make single rows scatter; the means of 16 such runs read the probes 0.3-2.8% off,
the walls' weight -2.2% to +0.8%; the medians of 7 the probes 0.8-2.0%), against the same hydrostatics
with the depth h the gauges read: the gauges within 0.5 dx of H (the surface-drift bound); the
probes' p within the L2 bound of rho g (h - y), the one above the water nan;
the force on the right wall within 5% of 1/2 rho g h^2 (medians measured -2.1% to -0.1%) and the
vertical force on all walls within 2% of the water's weight (-1.1% to +0.1%: the water is not
quite at rest). Those
two with the conservative gradient, whose wall terms are the force the water feels from the
walls; the corrected gradient takes no wall term (the walls act through the pressure equation's
boundary condition only), so forces reports the same ghost-pressure terms as an estimate there:
measured -5.3% and -4.0%, bound 10%."""
import re
import sys
from pathlib import Path

import os
# The sphdem tree: from RunFunctions (also for a copy of the tutorial elsewhere), else two levels up.
project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

case = Path(sys.argv[1]) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else Path(__file__).parent
rho, g, H = 1000.0, 9.81, 0.1
dx = sphdemPost.spacing(case, "water")
series = list(sphdemPost.series(case, "water"))  # read once: the last time and the later ones
t, water = series[-1]
y, p, U = water["position"][:, 1], water["p"], water["U"]
exact = rho * g * (H - y)


def pressure_error(data):
    """L2 of p - rho g (H - y) over the water, relative to rho g H."""
    return np.sqrt(np.mean((data["p"] - rho * g * (H - data["position"][:, 1])) ** 2)) / (rho * g * H)


# The largest error of the write times from 0.1 s (after the start's adjustment), not a median:
# a smooth pressure must hold at every time.
errors = [pressure_error(data) for time, data in series if time >= 0.1 - 1e-9]
l2 = float(np.max(errors)) if errors else pressure_error(water)
surface = water["freeSurface"] > 0
top0 = H - dx / 2
drift = abs(np.mean(y[surface & (y > H - 2 * dx)]) - top0) / dx
speed = np.max(np.linalg.norm(U, axis=1)) / np.sqrt(g * H)
found = re.search(r"^\s*pressureGradient\s+(\w+);", (case / "system" / "fvSolution").read_text(), re.M)
gradient = found.group(1) if found else "conservative"
order = np.argsort(y)
sphdemPost.write_csv(case / "postProcessing" / "hydrostaticTank" / "pressureProfile.csv", "y_m,p_Pa,p_exact_Pa",
                     [y[order], p[order], exact[order]], f"sphdem hydrostaticTank at t = {t} s; exact p = rho g (H - y)")
print(f"{gradient} gradient, t = {t:g} s: pressure L2 error {100 * l2:.3f}% of rho g H (the largest of {len(errors)} times from 0.1 s; "
      f"median {100 * float(np.median(errors)) if errors else 100 * l2:.3f}%), surface drift {drift:.3f} dx, max |U| {100 * speed:.4f}% of sqrt(gH)")

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(5, 5))
ax.plot(p, y, ".", ms=2, label="sphdem (every particle)")
ax.plot(rho * g * (H - np.linspace(0, H, 50)), np.linspace(0, H, 50), "k-", label="rho g (H - y)")
ax.set_xlabel("p [Pa]"); ax.set_ylabel("y [m]"); ax.legend(); ax.set_title(f"hydrostatic tank, t = {t:g} s")
fig.tight_layout(); fig.savefig(case / "postProcessing" / "hydrostaticTank" / "pressureProfile.png", dpi=100)


def measured(name):
    """The rows of a function object's file from t >= 0.5 s, their median (time dropped): the
    pressure waves' spikes (above) would carry a mean."""
    rows = np.atleast_2d(np.loadtxt(case / "postProcessing" / name / "0" / f"{name}.dat"))
    return np.median(rows[rows[:, 0] >= 0.5 - 1e-9, 1:], axis=0)


gauges = measured("gauges")
h = gauges.mean()
probes = measured("pressureProbes").reshape(4, 3)  # p Ux Uy per probe
probe_y = np.array([0.025, 0.05, 0.075])
probe_error = np.max(np.abs(probes[:3, 0] - rho * g * (h - probe_y))) / (rho * g * H)
wall_force = measured("rightWall")[6] / (0.5 * rho * g * h**2) - 1  # total_x
weight = water["mass"].sum() * g
floor_force = -measured("allWalls")[7] / weight - 1  # total_y
print(f"  function objects (median over t >= 0.5 s): gauges {', '.join(f'{x:.5f}' for x in gauges)} m (drift {abs(h - H) / dx:.3f} dx), "
      f"probes off rho g (h - y) by {100 * probe_error:.2f}% of rho g H, right wall {100 * wall_force:+.2f}% of 1/2 rho g h^2, "
      f"walls' vertical force {100 * floor_force:+.2f}% of the weight")

# name, value, bound, unit (relative: of rho g H, sqrt(g H), 1/2 rho g h^2, the weight)
# The pressure L2 bound of the default (conservative) gradient, 1.5% of rho g H at every write
# time, is the still water's target of a smooth pressure; the corrected gradient keeps p = 0 on
# the top layer, half a spacing below the surface (rho g dx/2 = 1.25% of rho g H here): 2%.
# The probes' bounds, on medians, stay 3% and 2%.
waves = 0.03 if gradient == "conservative" else 0.02
measures = [("pressure L2", l2, 0.015 if gradient == "conservative" else 0.02, "relative"), ("surface drift", drift, 0.5, "dx"),
            ("velocity", speed, 0.01 if gradient == "corrected" else 0.05, "relative"),
            ("gauges", np.max(np.abs(gauges - H)) / dx, 0.5, "dx"), ("probes", probe_error, waves, "relative"),
            ("side-wall force", abs(wall_force), 0.05 if gradient == "conservative" else 0.10, "relative"),
            ("walls' weight", abs(floor_force), 0.02 if gradient == "conservative" else 0.10, "relative")]
for name, value, bound, unit in measures:
    sphdemPost.record(case, f"{name} ({gradient})", value, bound, unit)
if "--check" in sys.argv:
    failures = [name for name, value, bound, _ in measures if not value < bound]
    if not np.all(np.isnan(probes[3])):
        failures.append("the probe above the water is not nan")
    if failures:
        sys.exit("validation bounds broken: " + ", ".join(failures))
