"""Stability suite bounds. Every variant must reach its end time (the solver stops by itself with
a message on a blow-up, so a crash or a NaN fails here) with every speed below 3 sqrt(2 g H),
three times the free-fall speed from the column height (impact jets exceed free fall, but not by
that much); the viscous column (nu = 1e-2, Re ~ 10) must be slower than the inviscid one, and the
large-step run must report that it reduced the step."""
import os
import sys
from pathlib import Path

project = Path(os.environ.get("SPHDEM_PROJECT_DIR", Path(__file__).resolve().parents[3]))
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

root = Path(sys.argv[1])
bound = 3 * np.sqrt(2 * 9.81 * 0.4572)
failures, peak = [], {}
for variant in ("impact", "viscous", "largeStep"):
    log = (root / variant / "log.isphDem").read_text()
    steps = list(sphdemPost.series(root / variant, "water"))
    peak[variant] = max(np.max(np.linalg.norm(d["U"], axis=1)) for _, d in steps)
    finished = "\nEnd\n" in log and abs(steps[-1][0] - 0.3) < 1e-9
    print(f"{variant:10s}: reached t = {steps[-1][0]:g} s, largest speed {peak[variant]:.3f} m/s (bound {bound:.2f})")
    if not finished: failures.append(f"{variant} did not finish")
    if not peak[variant] < bound: failures.append(f"{variant} speed {peak[variant]:.2f} m/s")
if not peak["viscous"] < peak["impact"]: failures.append("the viscous column is not slower")
if "exceeds the stable step" not in (root / "largeStep" / "log.isphDem").read_text(): failures.append("no warning about the step")
sys.exit("stability bounds broken: " + "; ".join(failures) if failures else 0)
