"""Porous hydrostatics: in the bed (y < 0.04) and in the clear water above (y > 0.06), away from
the free surface, the least-squares slope of p(y) must be -rho g within 2%; the pressure L2 error
against rho g (H - y) within 2% of rho g H (as the clear tank); no spurious flow: max |U| below
0.5% of sqrt(g H)."""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

case = Path(sys.argv[1])
rho, g, H = 1000.0, 9.81, 0.1
t, water = sphdemPost.latest(case, "water")
y, p, U, eps = water["position"][:, 1], water["p"], water["U"], water["porosity"]
failures = []
for name, zone in [("bed", y < 0.04), ("clear water", (y > 0.06) & (y < 0.09))]:
    slope = np.polyfit(y[zone], p[zone], 1)[0]
    error = slope / (-rho * g) - 1
    print(f"{name}: {zone.sum()} particles, porosity {eps[zone].mean():.3f}, dp/dy = {slope:.1f} Pa/m "
          f"({100 * error:+.2f}% of -rho g)")
    sphdemPost.record(case, f"pressure gradient {name}", abs(error), 0.02, "relative")
    if abs(error) > 0.02:
        failures.append(f"{name} pressure gradient off by {100 * error:.2f}%")
l2 = np.sqrt(np.mean((p - rho * g * (H - y)) ** 2)) / (rho * g * H)
speed = np.max(np.linalg.norm(U, axis=1)) / np.sqrt(g * H)
print(f"t = {t:g} s: pressure L2 error {100 * l2:.3f}% of rho g H, max |U| {100 * speed:.4f}% of sqrt(g H)")
sphdemPost.record(case, "pressure L2", l2, 0.02, "relative")
sphdemPost.record(case, "velocity", speed, 0.005, "relative")
if l2 > 0.02:
    failures.append("pressure L2 error")
if speed > 0.005:
    failures.append("spurious flow")
print("porous hydrostatics:", "FAILED: " + ", ".join(failures) if failures else "passed")
sys.exit(1 if failures else 0)
