"""Inlet (velocity): a supercritical open-channel flow, U = 1.5 m/s over H = 0.05 m (q = 0.075 m^2/s,
Froude 2.1, so the inflow sets both depth and velocity and the flat, nearly frictionless channel
keeps them), fed by the inlet buffer and leaving over a free overfall into an outlet. From 0.75 s
(the flow has crossed the channel) to the end:
  - the discharge the outlet logs and the water's through four sections (q = sum m u_x / (rho w)
    over a slab w = 0.1 m wide, averaged over the write times) within 2% of U H (the issue's bound;
    measured within 0.5%); the inlet's logged discharge too, which is bookkeeping (the buffer
    releases its layers at U whatever the flow does; only returned water would change it);
  - the depth the waterLevel gauges read, averaged, within 0.25 spacing of H (the surface is
    located to about 0.1 spacing; measured at most 0.08);
  - the flow's water (not the buffer's) held plus out minus in equal to the initial water to the
    log's six digits (bound 1e-5: one particle is 2.5e-4 of it)."""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
rho, U, H, t0 = 1000.0, 1.5, 0.05, 0.75
dx = sphdemPost.spacing(case, "water")
q = U * H

# Mass in and out against time, from the log's running totals.
totals = sphdemPost.open_boundaries(case)
if "upstream" not in totals or "belowBrink" not in totals:
    sys.exit("FAILED: log.isphDem has no 'Inlets:' or 'Outlets:' lines: constant/openBoundaries was not read")
inflow = totals["upstream"]
outflow = np.column_stack([totals["belowBrink"][:, 0], totals["belowBrink"][:, 1] + totals["farAway"][:, 1]])


def rate(series):
    """Mean discharge [m^2/s] from t0 on: the slope of the logged total."""
    a = series[series[:, 0] >= t0]
    return np.polyfit(a[:, 0], a[:, 1], 1)[0] / rho


errors = {"inlet": rate(inflow) / q - 1, "outlet": rate(outflow) / q - 1}
sections, width = (0.2, 0.4, 0.6, 0.8), 0.1
through = {x: [] for x in sections}
frames = list(sphdemPost.series(case, "water"))
for t, f in frames:
    if t < t0 - 1e-9:
        continue
    x, ux, m, flow = f["position"][:, 0], f["U"][:, 0], f["mass"], f["inlet"] == 0
    for xs in sections:
        slab = flow & (np.abs(x - xs) < width / 2)
        through[xs].append((m[slab] * ux[slab]).sum() / (rho * width))
for xs in sections:
    errors[f"x = {xs} m"] = np.mean(through[xs]) / q - 1
gauges = np.atleast_2d(np.loadtxt(case / "postProcessing" / "depth" / "0" / "depth.dat"))
depth = gauges[gauges[:, 0] >= t0, 1:].mean(axis=0)
initial = frames[0][1]["mass"].sum()  # the start's water: the buffer is filled at the first step
last = frames[-1][1]
balance = (last["mass"][last["inlet"] == 0].sum() + outflow[-1][1] - inflow[-1][1] - initial) / initial

print("discharge against U H = %.4f m^2/s (t >= %g s): " % (q, t0) + ", ".join(f"{k} {100 * v:+.2f}%" for k, v in errors.items()))
print("depth: " + ", ".join(f"{d:.5f}" for d in depth) + f" m (H = {H} m; at most {np.max(np.abs(depth - H)) / dx:.3f} spacings off)")
print(f"held + out - in - initial = {balance:.2e} of the initial")
for k, v in errors.items():
    sphdemPost.record(case, f"discharge {k}", abs(v), 0.02, "relative")
sphdemPost.record(case, "depth", np.max(np.abs(depth - H)) / dx, 0.25, "dx")
sphdemPost.record(case, "mass balance", abs(balance), 1e-5, "relative")
failures = [k for k, v in errors.items() if abs(v) > 0.02]
if np.max(np.abs(depth - H)) > 0.25 * dx:
    failures.append("depth")
if abs(balance) > 1e-5:
    failures.append("mass balance")
if failures:
    sys.exit("FAILED: " + ", ".join(failures))
