"""A dam break against a far wall (a column L = 0.6 m by H = 0.3 m in a tank 1.61 m long, the
geometry of Lobovsky et al. 2014): what the pressure probes on the far wall read, in units of
rho g H and of the time tau = t sqrt(g/H).

- noise: the standard deviation of each probe's p about its own running mean over
  delta tau = 0.1, in the quasi-static phase 3.5 <= tau <= 5.5 (after the impact and the run-up,
  while the water settles against the wall). A smooth pressure varies over the slosh's time
  scale (delta tau ~ 1), not from one step to the next; bound 0.05 rho g H, a twentieth of the
  hydrostatic pressure at the wall's foot there (about 0.75 rho g H).
- the impact peak at the lowest probe (3 mm), recorded for the study to compare resolutions.
- the water's mechanical energy at the write times never rises: walls, viscosity and the
  projection can only take energy away. Bound 0.5% of the energy the water can release
  (rho g L H^2 / 2 per metre), above round-off and the write times' sampling of the slosh.
"""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

case = Path(sys.argv[1])
rho, g, H, L = 1000.0, 9.81, 0.3, 0.6
scale = rho * g * H
probes = sphdemPost.function_object(case, "wallPressure")
tau = probes["Time"] * np.sqrt(g / H)
heights = [0.003, 0.015, 0.03, 0.08]
pressures = [probes[f"p({k})"] / scale for k in range(len(heights))]  # the probes' columns p(0), p(1), ...


noise = []
for y, p in zip(heights, pressures):
    wet = np.isfinite(p)
    t, pw = tau[wet], p[wet]
    window = (t >= 3.5) & (t <= 5.5)
    residual = pw - sphdemPost.running_mean(t, pw, 0.1)
    noise.append(np.std(residual[window]))
    jump = np.max(np.abs(np.diff(pw[(t >= 3.4) & (t <= 5.6)])))
    print(f"probe at {1000 * y:g} mm: noise {noise[-1]:.4f} rho g H, mean {np.mean(pw[window]):.3f}, "
          f"largest jump between samples {jump:.3f}, peak {np.max(pw):.3f} at tau {t[np.argmax(pw)]:.3f}")
peak = np.nanmax(pressures[0])

times, E = np.array([(t, sphdemPost.mechanical_energy(water, g)) for t, water in sphdemPost.series(case, "water")]).T
release = rho * g * L * H * H / 2
rise = np.max(E - np.minimum.accumulate(E)) / release
print(f"energy {E[0]:.2f} J/m at 0, {E[-1]:.2f} at {times[-1]:g} s; largest rise {100 * rise:.3f}% of {release:.1f} J/m")

sphdemPost.record(case, "wall-probe noise", max(noise), 0.05, "rho g H")
sphdemPost.record(case, "impact peak (3 mm probe)", peak, None, "rho g H")
sphdemPost.record(case, "energy rise", rise, 0.005, "relative")
failed = [name for name, bad in (("noise", max(noise) > 0.05), ("energy", rise > 0.005)) if bad]
sys.exit(f"bounds broken: {', '.join(failed)}" if failed else 0)
