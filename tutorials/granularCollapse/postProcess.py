"""Granular column collapse: runout and final height of the deposits of the cases a*/ against
the scaling laws of Lube et al. (2005) for two-dimensional columns,
    (L_inf - L0) / L0 = 1.2 a            for a < 1.8,     1.9 a^(2/3)   for a > 2.8,
    H_inf / L0        = a                for a < 1.15,    a^(2/5)       above,
(Lube, Huppert, Sparks & Freundt, Phys. Rev. E 72, 041301, 2005, as restated by Lagree, Staron &
Popinet, J. Fluid Mech. 686, 2011, eq. 3.1; between a = 1.8 and 2.8 the two runout laws are shown
and the nearer is compared.) a = H0/L0 is measured on the settled column at the gate release.
The front is where the deposit ends: the x beyond which less than 0.5% of the grain mass lies
(single grains rolling out ahead do not count); the height is the top of the column at the back
wall (the highest grain within 3 of the largest diameters of it, plus half that diameter). Both
come from the function objects of system/controlDict (deposit, columnTop).
Writes postProcessing/granularCollapse/{deposits.csv,front_a*.csv} and granularCollapse.png."""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[2]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sphdemPost

here = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent
release = 0.25  # [s] the gate starts to lift (constant/demProperties)
out = here / "postProcessing" / "granularCollapse"


def runout_law(a):
    if a < 1.8:
        return 1.2 * a, "1.2 a"
    if a > 2.8:
        return 1.9 * a ** (2 / 3), "1.9 a^(2/3)"
    low, high = 1.2 * a, 1.9 * a ** (2 / 3)
    return (low, "1.2 a (transition)") if abs(low) < abs(high) else (high, "1.9 a^(2/3) (transition)")


def height_law(a):
    return (a, "a") if a < 1.15 else (a ** 0.4, "a^(2/5)")


# [m] the largest diameter of system/createParticlesDict's distribution
d_max = float(sphdemPost.entry(here / "system" / "createParticlesDict", "regions/column/distribution/max"))


rows = []
fig, (axL, axH, axF) = plt.subplots(1, 3, figsize=(15, 4.5))
for case in sorted(here.glob("a*/"), key=lambda p: float(p.name[1:])):
    deposit, top = sphdemPost.function_object(case, "deposit"), sphdemPost.function_object(case, "columnTop")
    times, fronts, heights = deposit["Time"], deposit["front"], top["max"] + 0.5 * d_max
    L0 = float((case / "gatePosition").read_text())
    at_release = np.argmin(abs(times - release))
    H0 = heights[at_release]
    a = H0 / L0
    runout = (fronts[-1] - L0) / L0
    final = heights[-1] / L0
    law_r, name_r = runout_law(a)
    law_h, name_h = height_law(a)
    rows.append((a, L0, H0, fronts[-1], heights[-1], runout, law_r, (runout - law_r) / law_r, final, law_h,
                 (final - law_h) / law_h))
    print(f"{case.name}: a = {a:.3f} (L0 {L0} m, settled H0 {H0:.4f} m); runout (L-L0)/L0 = {runout:.3f} against "
          f"{name_r} = {law_r:.3f} ({100 * (runout - law_r) / law_r:+.1f}%); final height H/L0 = {final:.3f} against "
          f"{name_h} = {law_h:.3f} ({100 * (final - law_h) / law_h:+.1f}%)")
    sphdemPost.write_csv(out / f"front_{case.name}.csv", "time,front,height", [times, fronts, heights],
                         f"granularCollapse {case.name}: deposit front x and top height [m] against time [s]")
    axF.plot(times - release, (fronts - L0) / L0, label=f"a = {a:.2f}")

r = np.array(rows)
sphdemPost.write_csv(out / "deposits.csv",
                     "a,L0,H0,Linf,Hinf,runout,runoutLube,runoutError,height,heightLube,heightError",
                     [r[:, k] for k in range(r.shape[1])],
                     "granularCollapse: deposits against Lube et al. (2005) 2D scaling laws "
                     "(runout = (Linf-L0)/L0, height = Hinf/L0, errors relative)")
A = np.linspace(0.3, 5, 200)
axL.loglog(A[A < 1.8], 1.2 * A[A < 1.8], "k-", label="Lube et al. 2005: 1.2 a")
axL.loglog(A[A > 2.8], 1.9 * A[A > 2.8] ** (2 / 3), "k--", label="1.9 a^(2/3)")
axL.loglog(r[:, 0], r[:, 5], "o", label="sphdem DEM")
axL.set_xlabel("a = H0/L0 [-]"), axL.set_ylabel("(L - L0)/L0 [-]"), axL.legend(), axL.set_title("runout")
axH.loglog(A[A < 1.15], A[A < 1.15], "k-", label="a")
axH.loglog(A[A >= 1.15], A[A >= 1.15] ** 0.4, "k--", label="a^(2/5)")
axH.loglog(r[:, 0], r[:, 8], "o", label="sphdem DEM")
axH.set_xlabel("a [-]"), axH.set_ylabel("H/L0 [-]"), axH.legend(), axH.set_title("final height")
axF.set_xlabel("t - t_release [s]"), axF.set_ylabel("(x_front - L0)/L0 [-]"), axF.legend(), axF.set_title("front")
fig.tight_layout()
fig.savefig(out / "granularCollapse.png", dpi=110)
print(f"wrote {out / 'deposits.csv'} and {out / 'granularCollapse.png'}")
