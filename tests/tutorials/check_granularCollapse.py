"""granularCollapse: what the DEM must get right whatever the grains' shape (see the tutorial's
README for the measured deviations from Lube et al. 2005):
- the a = 0.5 column keeps its top: H_inf = H0 within 2% (the collapse only cuts a wedge off the
  front; the law says so up to a = 1.15, but here the a = 0.93 column already loses 10%, as the
  README reports, so the check holds to a < 0.7);
- the runout grows with the aspect ratio;
- each runout lies within 70% of the law of its regime (frictionless or stuck grains are off by
  factors of 3 or more; 2D spheres run 20-60% further than the experiments' sand);
- the deposits are at rest: the front moves less than one mean grain diameter (3 mm in the
  tutorial) over the last 0.2 s."""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1])
out = case / "postProcessing" / "granularCollapse"
rows = np.loadtxt(out / "deposits.csv", delimiter=",", comments="#", skiprows=2)
failures = []
distribution = case / "system" / "createParticlesDict"
d_mean = 0.5 * sum(float(sphdemPost.entry(distribution, f"regions/column/distribution/{e}")) for e in ("min", "max"))
a, H0, Hinf, L0, runout, err = rows[:, 0], rows[:, 2], rows[:, 4], rows[:, 1], rows[:, 5], rows[:, 7]
small = a < 0.7
# Named by the nominal aspect ratios of the a<ratio>/ cases (the rows' order), as the measured
# ones move with the grains' size.
nominal = sorted(float(p.name[1:]) for p in case.glob("a[0-9]*/"))
for k in range(len(a)):
    sphdemPost.record(case, f"runout a = {nominal[k]:g}", abs(err[k]), 0.7, "relative")
    if small[k]:
        sphdemPost.record(case, f"height loss a = {nominal[k]:g}", abs(Hinf[k] / H0[k] - 1), 0.02, "relative")
if not np.all(np.abs(Hinf[small] / H0[small] - 1) < 0.02):
    failures.append(f"small columns lost height: H_inf/H0 = {Hinf[small] / H0[small]}")
if not np.all(np.diff(runout) > 0):
    failures.append(f"runout does not grow with a: {runout}")
if not np.all(np.abs(err) < 0.7):
    failures.append(f"runout errors against Lube et al. beyond 70%: {err}")
for f in sorted(out.glob("front_a*.csv")):
    t, front, _ = np.loadtxt(f, delimiter=",", comments="#", skiprows=2).T
    late = t >= t[-1] - 0.2 - 1e-9
    if front[late].max() - front[late].min() > d_mean:
        failures.append(f"{f.name}: front still moving at the end ({front[late].min()} .. {front[late].max()} m)")
print("\n".join(failures) if failures else f"granularCollapse: checks passed (runout errors {np.round(100 * err)}%)")
sys.exit(1 if failures else 0)
