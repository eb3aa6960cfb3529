"""Inlet (level): a reservoir held at H = 0.2 m by a level inlet overflows a broad-crested weir
(height P = 0.1 m, 1:1 ramp, crest 0.3 m long); the water falls beyond it into an outlet. Over the
steady part, t = 2-4 s (the start's surge over the crest has passed by 1.5 s):
  - the inflow the inlet logs and the outflow the outlet logs agree within 2% (the overflow is
    steady and the level inlet gives what the weir draws; measured within 1%);
  - the level beside the inlet, averaged, within half a spacing of H (the water there moves at
    the approach velocity V, so it stands V^2/2g = 0.3 spacing below the buffer's level);
  - the discharge against critical flow on the crest, q_c = sqrt(g) (2/3 E)^(3/2) with the
    specific energy over the crest E = y - P + (q/y)^2 / 2g from the reservoir depth y at the inlet:
    a discharge coefficient q / q_c between 0.80 and 1.0. Critical flow is the ideal fluid's most
    a weir passes (1.0); measured broad-crested weirs reach 0.85-0.98 by their nose's shape
    (Bos 1976, Discharge Measurement Structures); a level inlet that fed short or a crest that
    leaked would leave that band. Measured 0.92 at this resolution (10 spacings of head)."""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
rho, g, H, P, t0 = 1000.0, 9.81, 0.2, 0.1, 2.0
dx = sphdemPost.spacing(case, "water")

totals = sphdemPost.open_boundaries(case)
if "sea" not in totals or "fallen" not in totals:
    sys.exit("FAILED: log.isphDem has no 'Inlets:' or 'Outlets:' lines: constant/openBoundaries was not read")
inflow, outflow = totals["sea"], totals["fallen"]


def rate(series):
    """Mean discharge [m^2/s] from t0 on: the slope of the logged total."""
    a = series[series[:, 0] >= t0]
    return np.polyfit(a[:, 0], a[:, 1], 1)[0] / rho


q_in, q_out = rate(inflow), rate(outflow)
gauges = np.atleast_2d(np.loadtxt(case / "postProcessing" / "depth" / "0" / "depth.dat"))
levels = gauges[gauges[:, 0] >= t0, 1:].mean(axis=0)
y = levels[0]
q = 0.5 * (q_in + q_out)
E = y - P + (q / y) ** 2 / (2 * g)
q_critical = np.sqrt(g) * (2 * E / 3) ** 1.5
cd = q / q_critical
print(f"t >= {t0:g} s: inflow {q_in:.5f}, outflow {q_out:.5f} m^2/s ({100 * (q_out / q_in - 1):+.2f}%); "
      f"level beside the inlet {y:.5f} m ({(y - H) / dx:+.2f} spacings), before the weir {levels[1]:.5f} m, on the crest {levels[2]:.5f} m; "
      f"discharge coefficient q / q_critical = {q:.5f} / {q_critical:.5f} = {cd:.3f}")
sphdemPost.record(case, "outflow against inflow", abs(q_out / q_in - 1), 0.02, "relative")
sphdemPost.record(case, "level beside the inlet", abs(y - H) / dx, 0.5, "dx")
sphdemPost.record(case, "discharge coefficient", cd, 1.0, "", lower=0.80)
failures = []
if abs(q_out / q_in - 1) > 0.02:
    failures.append("inflow and outflow differ")
if abs(y - H) > 0.5 * dx:
    failures.append("the level is not held")
if not 0.80 <= cd <= 1.0:
    failures.append("discharge coefficient out of 0.80-1.0")
if failures:
    sys.exit("FAILED: " + ", ".join(failures))
