"""gateCollapse (the test suite runs Allrun -quick: the 3 mm case to 0.2 s, the collapse's first
stage), from postProcessing/gateCollapse/fronts_base.csv. Bounds:
- the run reached its end time with all its beads (none lost through the walls);
- airborne beads more than 2 d above the local water surface (the source paper's defect, beads
  scattered near the surface) at most 1% of the beads at any write time;
- the fronts at the end within 10% of this resolution's documented run (README.md): a change of
  the physics that moves the collapse by more than that is a change of the documented result
  and must be documented with it;
- the water at the porosity floor at most 3% of its mass at any write time: measured 1.1-1.4%
  over 0.06-0.2 s (drained pores at the bead mass's face, README.md); a porosity estimate gone
  wrong in the saturated bed (eps 0.40-0.42 there, the floor 0.35) would put a large part of the
  bed's 79% of the water at it.
check_gateCollapse3D.py applies the same to the 3D variant.
"""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402


def check(case, name, end, n_beads, documented):
    """documented: the README's water and bead fronts [m] at t = end."""
    rows = np.loadtxt(case / "postProcessing" / "gateCollapse" / "fronts_base.csv", delimiter=",", comments="#", skiprows=2)
    failures = []
    t, water, beads, above, airborne, at_floor = rows.T
    if t[-1] < end - 1e-9:
        failures.append(f"the run ended at {t[-1]} s, before {end} s")
    n = len(sphdemPost.latest(case, "beads")[1]["position"])
    if n != n_beads:
        failures.append(f"{n} beads at the end, not {n_beads} (lost through the walls: postProcessing/lostGrains)")
    if not at_floor.max() <= 0.03:
        failures.append(f"{100 * at_floor.max():.2f}% of the water at the porosity floor (bound 3%)")
    if airborne.max() > 0.01 * n_beads:
        failures.append(f"up to {int(airborne.max())} airborne beads above the water (bound 1% = {int(0.01 * n_beads)})")
    at = {"water": float(np.interp(end, t, water)), "beads": float(np.interp(end, t, beads))}
    for phase, value in at.items():
        if abs(value / documented[phase] - 1) > 0.10:
            failures.append(f"{phase} front at {end} s {value:.3f} m, documented {documented[phase]} m (bound 10%)")
    print(f"{name} at {end} s: water front {at['water']:.3f} m, bead front {at['beads']:.3f} m, "
          f"beads above the water max {int(above.max())}, airborne max {int(airborne.max())}, "
          f"water at the porosity floor max {100 * at_floor.max():.2f}% of its mass")
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)


if __name__ == "__main__":
    check(Path(sys.argv[1]), "gateCollapse", 0.2, 7920, {"water": 0.408, "beads": 0.356})
