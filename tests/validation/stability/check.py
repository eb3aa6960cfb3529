"""Stability suite bounds (Allrun lists the variants).
Running variants: each must reach its end time (the solver stops by itself with a message on a
blow-up, so a crash or a NaN fails here) with every speed below a bound:
  - the columns (impact, viscous, largeStep, inviscid): 3 sqrt(2 g H), three times
    the free-fall speed from the column height (impact jets exceed free fall, not by that much);
  - wallImpact and noGravity: 4 and 3 x the speed they are thrown at (10 and 1 m/s): the jet
    the impact drives up the wall is the fastest water (measured 2.7 and 1.8 x; a flip-through
    impact's jet runs at several times the impact speed), a blow-up reaches hundreds; noGravity's
    kinetic energy at the end at most 1% above the start's (nothing but the walls acts on it, and
    the pressure gradient can only take energy out: doc/isph.md; measured -91%, the water stops
    against the far wall);
  - singleParticle: 1.5 x the free-fall speed from its 0.2 m, and at rest on the floor at the end;
  - lowPorosity (the column onto a dry bed of porosity 0.1): the columns' bound (it blew up at the
    bed's face, and the energy guard stopped it, while the free surface was p = 0 on the flagged
    particles; measured 3.3 m/s now);
The viscous column (nu = 1e-2, Re ~ 10) must be slower than the inviscid one, and the large-step
run must report that it reduced the step.
Stopping variants: exit status non-zero and one clear message naming what is wrong: coincident
(createParticles names the overlapping regions), emptyWater (the empty set), absurdSpeed (the
velocity file and the speed that leaves no stable step). (The energy guard's stop is testEnergyGuard's.)"""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

root = Path(sys.argv[1])
g, H = 9.81, 0.4572
column = 3 * np.sqrt(2 * g * H)
bounds = {"impact": column, "viscous": column, "largeStep": column, "inviscid": column,
          "wallImpact": 40.0, "noGravity": 3.0, "singleParticle": 1.5 * np.sqrt(2 * g * 0.2), "lowPorosity": column}
ends = {"wallImpact": 0.05}
failures, peak = [], {}


def energy(d):
    return 0.5 * np.sum(d["mass"] * np.sum(d["U"] ** 2, axis=1))


for variant, bound in bounds.items():
    log = (root / variant / "log.isphDem").read_text()
    steps = list(sphdemPost.series(root / variant, "water"))
    peak[variant] = max(np.max(np.linalg.norm(d["U"], axis=1)) for _, d in steps)
    end = ends.get(variant, 0.3)
    finished = "\nEnd\n" in log and abs(steps[-1][0] - end) < 1e-9
    extra = ""
    if variant == "noGravity":
        gain = energy(steps[-1][1]) / energy(steps[0][1]) - 1
        extra = f", kinetic energy {100 * gain:+.2f}% of the start's"
        if gain > 0.01: failures.append(f"noGravity gained {100 * gain:.2f}% kinetic energy")
    if variant == "singleParticle":
        y, speed = steps[-1][1]["position"][0, 1], np.linalg.norm(steps[-1][1]["U"][0])
        extra = f", at the end at y = {y:.4f} m moving {speed:.2e} m/s"
        if not (y < 0.01 and speed < 0.05): failures.append("the single particle is not at rest on the floor")
    print(f"{variant:14s}: reached t = {steps[-1][0]:g} s, largest speed {peak[variant]:.3f} m/s (bound {bound:.2f}){extra}")
    if not finished: failures.append(f"{variant} did not finish")
    if not peak[variant] < bound: failures.append(f"{variant} speed {peak[variant]:.2f} m/s")
if not peak["viscous"] < peak["impact"]: failures.append("the viscous column is not slower")
if "exceeds the stable step" not in (root / "largeStep" / "log.isphDem").read_text(): failures.append("no warning about the step")

expected = {"coincident": ["the fluid regions 'water', 'twice'", "overlap"], "emptyWater": ["water", "empty"],
            "absurdSpeed": ["water/U", "fastest particle moves at 1e+20 m/s", "stable time step"]}
for variant, words in expected.items():
    status = int((root / variant / "exitStatus").read_text())
    logs = "".join(p.read_text() for p in sorted((root / variant).glob("log.*")))
    fatal = [line for line in logs.splitlines() if "FATAL ERROR" in line]
    message = logs[logs.find("FATAL ERROR"):].splitlines()[1].strip() if fatal else ""
    print(f"{variant:14s}: exit status {status}: {message}")
    if status == 0: failures.append(f"{variant} did not stop")
    if len(fatal) != 1 or not all(w in message for w in words): failures.append(f"{variant}: no single clear message")
sys.exit("stability bounds broken: " + "; ".join(failures) if failures else 0)
