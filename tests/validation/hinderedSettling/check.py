"""Hindered settling: a wall-to-wall block of beads at porosity eps settles through a closed tank,
so the water it displaces flows up through it: (1 - eps) v_s + eps v_f = 0, the slip is v_s / eps.
In a uniform suspension the water's momentum gives grad p = rho g + n F_d / eps, so each grain's
balance m_s g - V_s grad p + F_d = 0 gives
    F_d = eps (rho_s - rho_f) V_s g,   F_d = beta(eps, |v_s| / eps) |v_s| / eps,
with Di Felice's beta (written out here from the paper): 1/2 C_D rho pi d^2/4 eps^(2 - chi) |u|,
C_D = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2), Re = eps |u| d / nu.
Measured: the mean vertical velocity of the middle half of the block (by height; its edges are
not uniform suspension) over 0.1 <= t <= 0.25 s.
Bounds: the ratios v(eps) / v(0.9) within 7% of the law's (the test's point: the settling speed
falls with eps as the drag law says; measured +1.2% at 0.8, +5.1% at 0.7, since grains beside
the walls get their full drag (walls count as filled space in the wetted fraction; before, with
up to a quarter of it missing there, -1.3% and +3.6%); Di Felice's drag without its porosity
factor eps^(2 - chi) would move the ratio at 0.7 by about 20%); each speed within 20% of the
uniform suspension's. Measured 12-16% slow at every eps (12-15%, the same at 0.06 and
0.12 m width, with an earlier porosity-rate source 1/eps too small: not a wall effect); in
the block's middle the water rises 30-55% faster than the flux balance
(1 - eps) v_s + eps v_f = 0 says, because the block, a heavy suspension over clear water, starts
overturning (water down at the walls, up in the middle), which raises the slip and the drag.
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
Vs = np.pi * d**3 / 6


def di_felice(eps, u):
    Re = max(eps * u * d / nu, 1e-12)
    cd = (0.63 + 4.8 / np.sqrt(Re)) ** 2
    chi = 3.7 - 0.65 * np.exp(-((1.5 - np.log10(Re)) ** 2) / 2)
    return 0.5 * cd * rho * np.pi * d * d / 4 * eps ** (2 - chi) * u * u


def predicted(eps):
    lo, hi = 1e-6, 2.0  # settling speed [m/s], by bisection
    for _ in range(200):
        v = 0.5 * (lo + hi)
        if di_felice(eps, v / eps) > eps * (rho_s - rho) * Vs * g:
            hi = v
        else:
            lo = v
    return v


case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
failed = False
speeds, predictions = [], []
print(f"{'eps':>5s} {'measured [m/s]':>15s} {'predicted [m/s]':>16s} {'error':>8s}")
for eps in (0.9, 0.8, 0.7):
    samples = []
    for t, b in sphdemPost.series(case / f"eps{eps}", "beads"):
        if 0.1 - 1e-9 <= t <= 0.25 + 1e-9:
            y = b["position"][:, 1]
            lo, hi = np.percentile(y, [25, 75])
            middle = (y >= lo) & (y <= hi)
            samples.append(-b["U"][middle, 1].mean())
    v, ref = np.mean(samples), predicted(eps)
    speeds.append(v)
    print(f"{eps:5.2f} {v:15.4f} {ref:16.4f} {100 * (v / ref - 1):7.1f}%")
    sphdemPost.record(case, f"settling speed eps {eps}", abs(v / ref - 1), 0.20, "relative")
    if abs(v / ref - 1) > 0.20:
        print(f"FAILED: eps {eps} settles off the prediction by more than 20%")
        failed = True
    predictions.append(ref)
for k, eps in ((1, 0.8), (2, 0.7)):
    measured, law = speeds[k] / speeds[0], predictions[k] / predictions[0]
    print(f"v({eps}) / v(0.9): {measured:.3f}, the law's {law:.3f} ({100 * (measured / law - 1):+.1f}%)")
    sphdemPost.record(case, f"speed ratio eps {eps} / 0.9", abs(measured / law - 1), 0.07, "relative")
    if abs(measured / law - 1) > 0.07:
        print(f"FAILED: the settling speed at eps {eps} does not fall with eps as the law says (bound 7%)")
        failed = True
if not speeds[0] > speeds[1] > speeds[2]:
    print("FAILED: the settling speed does not fall with the porosity")
    failed = True
sys.exit(1 if failed else 0)
