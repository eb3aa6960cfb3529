"""porousDamBreak (the test suite runs Allrun -quick, 10 mm particles): the free surface against Liu
et al. (1999) at every measured time for both closures, from the tutorial's
postProcessing/porousDamBreak/rms.csv. Bound: mean RMS over t > 0 below 0.015 m (6% of the 0.24 m
reservoir) and no single time above 0.025 m. Measured 0.0088 m (van Gent) at 10 mm; a solver that
loses the water that enters the dam (each particle carrying eps rho V0 wherever it is, as before
this bound) measured 0.023 m, so the bound catches mass loss in the porous zone."""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1])
table = case / "postProcessing" / "porousDamBreak" / "rms.csv"
lines = [l for l in table.read_text().splitlines() if not l.startswith("#")]
names = lines[0].split(",")[1:]
values = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
t = values[:, 0]
failures = []
for k, name in enumerate(names):
    rms = values[t > 0, k + 1]
    print(f"{name}: mean RMS {rms.mean():.4f} m, largest {rms.max():.4f} m over {len(rms)} times")
    sphdemPost.record(case, f"mean RMS {name.removeprefix('rms_')}", rms.mean(), 0.015, "m")
    sphdemPost.record(case, f"largest RMS {name.removeprefix('rms_')}", rms.max(), 0.025, "m")
    if not (rms.mean() < 0.015 and rms.max() < 0.025):
        failures.append(name)
assert len(names) == 2, f"expected two closures in {table}, found {names}"
if failures:
    sys.exit("porousDamBreak: free surface off the measurements for " + ", ".join(failures))
