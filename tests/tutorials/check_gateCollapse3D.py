"""gateCollapse3D (the test suite runs Allrun -quick: to 0.06 s, the collapse's first stage) with
the bounds of check_gateCollapse.py: end time reached with all 8640 beads, airborne beads above
the water at most 1%, water at the porosity floor at most 3%, fronts at 0.06 s within 10% of the
documented quick run (README.md)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from check_gateCollapse import check  # noqa: E402

check(Path(sys.argv[1]), "gateCollapse3D", 0.06, 8640, {"water": 0.090, "beads": 0.065})
