"""gateCollapse (the test suite runs Allrun -quick: the 3 mm case to 0.2 s, the collapse's first
stage), from postProcessing/gateCollapse/fronts_base.csv. Bounds:
- the run reached 0.2 s with all 7920 beads (none lost through the walls);
- airborne beads more than 2 d above the local water surface (the source paper's defect, beads
  scattered near the surface) at most 1% of the beads at any write time;
- the fronts at 0.2 s within 10% of this resolution's documented run (README.md: water 0.390 m,
  beads 0.383 m): a change of the physics that moves the collapse by more than that is a change
  of the documented result and must be documented with it.
"""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ.get("SPHDEM_PROJECT_DIR", Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1])
rows = np.loadtxt(case / "postProcessing" / "gateCollapse" / "fronts_base.csv", delimiter=",", comments="#", skiprows=2)
failures = []
t, water, beads, above, airborne = rows.T
if t[-1] < 0.2 - 1e-9:
    failures.append(f"the run ended at {t[-1]} s, before 0.2 s")
n_beads = len(sphdemPost.latest(case, "beads")[1]["position"])
if n_beads != 7920:
    failures.append(f"{n_beads} beads at the end, not 7920 (lost through the walls: postProcessing/lostGrains)")
if airborne.max() > 0.01 * 7920:
    failures.append(f"up to {int(airborne.max())} airborne beads above the water (bound 1% = 79)")
documented = {"water": 0.390, "beads": 0.383}
at = {"water": float(np.interp(0.2, t, water)), "beads": float(np.interp(0.2, t, beads))}
for name, value in at.items():
    if abs(value / documented[name] - 1) > 0.10:
        failures.append(f"{name} front at 0.2 s {value:.3f} m, documented {documented[name]} m (bound 10%)")
print(f"gateCollapse at 0.2 s: water front {at['water']:.3f} m, bead front {at['beads']:.3f} m, "
      f"beads above the water max {int(above.max())}, airborne max {int(airborne.max())}")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
