"""A packed bed of beads under upward seepage (periodic column, transmissive drag with Ergun's
closure), driven at 0.9 (held) and 1.1 (lifted) of the drive that fluidises it (Allrun).
Lift-off: the held bed's centre must not rise by 0.1 d (it may settle into the slack of its pack
between the side walls, measured 0.07 d, but by less than half a diameter), the lifted one must
rise by more than one diameter (the criterion Delta p / L > (1 - eps)(rho_s - rho_f) g, as the
water's momentum balance over the period states it).
Ergun: the held bed's frictional pressure gradient, averaged over the second half of the run
(every 5 ms), where the flow must be steady (U changing by at most 5%: that moves Ergun's gradient
by under 10%), against Ergun's for the measured superficial velocity U = <eps v_y> and porosity
eps of the bed's interior (farther than h_c = 3d from the walls and the bed's ends),
    dp/L = 150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 rho (1 - eps) U^2 / (eps^3 d),
read three ways:
- taps (bound 5%, the issue's; measured -1.3% +- 1.7% and +0.2% +- 1.8% on two builds that differ
  in round-off only): the mean pressures of two bands of clear
  water (two spacings thick) h_c beyond the bed's ends, as a permeameter's pressure taps read them,
  over the bed's equivalent length L = N V_s / (W (1 - eps)),
      dp/L = ((p_below - p_above) - (G_y + rho g)(y_above - y_below)) / L;
  the bed's ends, where the porosity is smoothed over h_c, resist less than a sharp bed's (6% low
  on a bed of 22 d, so the bed is 44 d long);
- momentum (bound 5%; measured -3.1%, -3.2%): the water's momentum over the period, dp/L = -(G_y + rho g) H / L
  (H the period), which also counts the side walls' friction as bed drag;
- interior slope (bound 10%; measured +3.9% +- 3.0%, +6.0% +- 3.3%): the slope of the water's pressure in the
  bed's interior, dp/L = -dp/dy - G_y - rho g (G_y the imposed mean gradient). Noisier (one write
  time's slope scatters by +-27%), and biased where the particles' volumes vary (in the bed
  0.39-0.87 of the clear-water mass as water circulates through the period): the conservative
  pressure gradient the water feels then differs from the slope of its pressure field (+12% on
  the 22 d bed). A drag off by its own order fails all three: a transmissive drag without its
  1/(1 - eps) is 40% low; a buoyancy counted twice lifts the held bed.
"""
import os
import sys
from pathlib import Path

import numpy as np

# The sphdem tree: from RunFunctions (also for a copy of the case elsewhere), else three levels up.
project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

rho, nu, g, d, rho_s = 1000.0, 1e-6, 9.81, 2.7e-3, 2500.0
width, hc = 0.06, 3 * 2.7e-3  # the water's width between the walls (createParticlesDict)
case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
dx = sphdemPost.spacing(case / "held", "water")


def domain_entry(run, key):
    """The second component of a vector entry of constant/domainProperties."""
    text = (case / run / "constant" / "domainProperties").read_text()
    return float(text.split(key)[1].split(")")[0].split()[-1])


def bed_centre(run):
    return [(t, data["position"][:, 1].mean(), data["position"][:, 1].min(), data["position"][:, 1].max(), len(data["position"]))
            for t, data in sphdemPost.series(case / run, "beads")]


failed = False
G = domain_entry("held", "meanPressureGradient")
period = domain_entry("held", "max") - domain_entry("held", "min")  # periodic in y
held_history = bed_centre("held")
beds = {t: (lo, hi, n) for t, _, lo, hi, n in held_history}
rows = []
for t, w in sphdemPost.series(case / "held", "water"):
    lo, hi, n_beads = beds[min(beds, key=lambda s: abs(s - t))]
    x, y, p = w["position"][:, 0], w["position"][:, 1], w["p"]
    core = (x > hc) & (x < width - hc)
    inside = core & (y > lo + hc) & (y < hi - hc)
    eps = w["porosity"][inside]
    U = np.mean(eps * w["U"][inside, 1])
    slope = np.polyfit(y[inside], p[inside], 1)[0]
    length = n_beads * np.pi * d**2 / 6 / (width * (1 - eps.mean()))
    below = core & (y > lo - d / 2 - hc - 2 * dx) & (y < lo - d / 2 - hc)
    above = core & (y > hi + d / 2 + hc) & (y < hi + d / 2 + hc + 2 * dx)
    taps = ((p[below].mean() - p[above].mean()) - (G + rho * g) * (y[above].mean() - y[below].mean())) / length
    rows.append((t, U, eps.mean(), -slope - G - rho * g, taps, -(G + rho * g) * period / length))
rows = np.array(rows)
late = rows[rows[:, 0] >= rows[-1, 0] / 2]
U, eps, measured = late[:, 1].mean(), late[:, 2].mean(), late[:, 3].mean()
taps, momentum = late[:, 4].mean(), late[:, 5].mean()
spread = late[:, 3].std() / np.sqrt(len(late))  # standard error of the mean over the write times
ergun = 150 * rho * nu * (1 - eps) ** 2 * U / (eps**3 * d**2) + 1.75 * rho * (1 - eps) * U**2 / (eps**3 * d)
# The flow's change over the second half, from a straight-line fit of U (single write times are noisy).
slope_U = np.polyfit(late[:, 0], late[:, 1], 1)[0]
drift = abs(slope_U * (late[-1, 0] - late[0, 0]) / U)
threshold = (1 - eps) * (rho_s - rho) * g
print(f"held bed interior: eps {eps:.4f}, U {1e3 * U:.3f} mm/s (change over the second half {100 * drift:.2f}%)")
print(f"  frictional gradient {measured:.0f} +- {spread:.0f} Pa/m ({len(late)} write times), Ergun {ergun:.0f} Pa/m: {100 * (measured / ergun - 1):+.2f}% "
      f"({measured / threshold:.2f} of the fluidisation gradient {threshold:.0f} Pa/m)")
print(f"  the same from the taps {taps:.0f} +- {late[:, 4].std() / np.sqrt(len(late)):.0f} Pa/m ({100 * (taps / ergun - 1):+.2f}%), "
      f"from the momentum {momentum:.0f} Pa/m ({100 * (momentum / ergun - 1):+.2f}%)")
if drift > 0.05:
    print("FAILED: the held flow is not steady")
    failed = True
for reading, value, bound in (("taps", taps, 0.05), ("momentum", momentum, 0.05), ("interior slope", measured, 0.10)):
    sphdemPost.record(case, f"Ergun gradient from the {reading}", abs(value / ergun - 1), bound, "relative")
    if abs(value / ergun - 1) > bound:
        print(f"FAILED: the frictional gradient from the {reading} is off Ergun's by more than {100 * bound:.0f}%")
        failed = True
for run, must_lift in (("held", False), ("lifted", True)):
    history = held_history if run == "held" else bed_centre(run)
    rise = (history[-1][1] - history[0][1]) / d
    sphdemPost.record(case, f"{run} bed rise", rise, None, "d")
    print(f"{run}: bed centre moved {rise:+.3f} d by t = {history[-1][0]:.3f} s")
    if must_lift and rise < 1:
        print(f"FAILED: the {run} bed did not lift")
        failed = True
    if not must_lift and not -0.5 < rise < 0.1:
        print(f"FAILED: the {run} bed {'rose' if rise > 0 else 'collapsed'}")
        failed = True
sys.exit(1 if failed else 0)
