"""breakwaterScour (the test suite runs Allrun -quick: 0.5 s, the overflow's first plunge into the
harbour), from the tutorial's outputs. Bounds:
- the run reached 0.5 s and wrote every output (overflow.csv/png, snapshots.png, the scour
  profiles);
- no stone lost, and the mound's fixed stones exactly where they were made;
- the sea gauge (x = 0.4 m) within 1.5 spacings (1.5 cm) of the inlet's level 0.37 m over
  0.1-0.5 s: the drawdown the overflow's start sends into the sea (measured 1.1 cm at 0.5 s; the
  5 s run's lowest is 1.5 cm at 0.7 s, after which the inlet has filled it back to 3-4 mm);
- the level inlet has begun to feed by 0.5 s, when that drawdown reaches it (its buffer moves
  into the sea; its holding the level over a longer run is validation_weirOverflow's check);
- the water's horizontal force on the caisson over 0.1-0.5 s within 20% of the quasi-static push
  of the two levels, 407 N/m (measured -10%: the overflow draws the sea face's pressure down near
  the crown); a force that missed a face, or counted one twice, would be off by 4% to 100%;
- that force as sampled every 0.01 s scatters by at most 10% of its mean about its running mean
  over 0.1 s (0.1-0.5 s; issue 23's bound for a wall load read without filtering): measured 1.3%
  here and 2.6% over the 5 s run's steady half; the pressure of flagged free-surface particles
  set to p = 0 made single samples scatter by +-50%."""
import os
import sys
from pathlib import Path

import numpy as np

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

case = Path(sys.argv[1])
failures = []
out = case / "postProcessing"
for f in ["breakwaterScour/overflow.csv", "breakwaterScour/overflow.png", "breakwaterScour/snapshots.png",
          "scourProfile/profiles.csv", "scourProfile/maxScour.csv", "scourProfile/scourProfile.png"]:
    if not (out / f).is_file():
        failures.append(f"missing {f}")
frames = list(sphdemPost.series(case, "gravel"))
(t0, first), (t_end, last) = frames[0], frames[-1]
if t_end < 0.5 - 1e-9:
    failures.append(f"the run ended at {t_end} s")
if len(last["id"]) != len(first["id"]):
    failures.append(f"stones lost: {len(first['id'])} -> {len(last['id'])}")
start = {int(i): x for i, x in zip(first["id"], first["position"])}
fixed = last["fixed"] if "fixed" in last else np.zeros(len(last["id"]))
held = [int(i) for i, f in zip(last["id"], fixed) if f == 1]
moved = max((np.linalg.norm(x - start[int(i)]) for i, x, f in zip(last["id"], last["position"], fixed) if f == 1), default=0.0)
if not held:
    failures.append("no fixed stones: the mound is not held")
levels = sphdemPost.function_object(case, "levels")
window = (levels["Time"] >= 0.1) & (levels["Time"] <= 0.5)
sea_off = np.max(np.abs(levels["height(0)"][window] - 0.37))
feeding = np.max(sphdemPost.open_boundaries(case)["sea"][:, 2])  # the buffer's fastest velocity [m/s]
force = sphdemPost.function_object(case, "caissonForce")
window = (force["Time"] >= 0.1) & (force["Time"] <= 0.5)
fx = np.mean(force["pressure_x"][window] + force["viscous_x"][window])
scatter = sphdemPost.scatter(force["Time"][window], (force["pressure_x"] + force["viscous_x"])[window], 0.1) / fx
rho, g, sea, harbour, crown, base = 1000.0, 9.81, 0.37, 0.13, 0.32, 0.072  # tutorials/breakwaterScour
push = 0.5 * rho * g * ((sea - base) ** 2 - (sea - crown) ** 2 - (harbour - base) ** 2)
print(f"breakwaterScour: t = {t_end:g} s, {len(last['id'])} stones ({len(held)} fixed, moved at most {moved:.1e} m); "
      f"sea gauge within {sea_off * 1000:.1f} mm of 0.37 m, the inlet's buffer up to {feeding:.3f} m/s; caisson Fx {fx:.1f} N/m ({100 * (fx / push - 1):+.1f}% of {push:.0f}), scattering {100 * scatter:.1f}% between samples")
if moved > 0:
    failures.append("fixed stones moved")
if sea_off > 0.015:
    failures.append("the sea level is not held")
if not feeding > 0:
    failures.append("the inlet has not fed")
if abs(fx / push - 1) > 0.2:
    failures.append("caisson force off the quasi-static push")
if not scatter <= 0.10:
    failures.append(f"caisson force scatters by {100 * scatter:.1f}% between samples (bound 10%)")
if failures:
    sys.exit("FAILED: " + ", ".join(failures))
