"""Outlets: the dam break's surge runs into an outlet zone (x > 0.35 m) and leaves the case. The
water held at the last write time plus the total mass the outlet logged must equal the initial
water to the log's six significant digits (bound 1e-5 of it: a particle lost or counted twice is
3e-4); at a write time no particle may be inside the outlet by more than a spacing (the outlet
takes the water out between steps, so what the last step moved in is still there, by less than
0.1 h); a fair part of the water must
have left (more than 5%: the surge reaches the outlet at about 0.15 s); and the run must reach
its end time (the solver copes with its set shrinking between steps)."""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
frames = list(sphdemPost.series(case, "water"))
initial, (t_end, last) = frames[0][1]["mass"].sum(), frames[-1]
totals = sphdemPost.open_boundaries(case)
if "farEnd" not in totals:
    sys.exit("FAILED: log.isphDem has no 'Outlets:' line: the solver did not read constant/openBoundaries")
out = totals["farEnd"][-1, 1]
balance = (last["mass"].sum() + out - initial) / initial
dx = 0.0028575
inside = max(int((f["position"][:, 0] > 0.35 + dx).sum()) for _, f in frames)
print(f"outlet: t = {t_end:g} s, {len(frames[0][1]['mass'])} -> {len(last['mass'])} particles, {100 * out / initial:.1f}% of the water out; "
      f"held + out - initial = {balance:.2e} of the initial; particles over a spacing inside the outlet at a write time: {inside}")
failures = []
if abs(balance) > 1e-5: failures.append("mass not balanced")
if inside: failures.append("particles left inside the outlet")
if out / initial < 0.05: failures.append("hardly any water left")
if abs(t_end - 0.3) > 1e-9: failures.append("the run did not reach 0.3 s")
if failures:
    sys.exit("FAILED: " + ", ".join(failures))
