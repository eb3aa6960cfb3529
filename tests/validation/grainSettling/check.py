"""One grain settling in still water: the velocity history of isphDem against the ODE
    m dv/dt = (rho_s - rho_f) V g - F_d(v),   V = pi d^3 / 6, m = rho_s V,
with the drag law written out here from its paper (independent of the C++):
    Stokes:     F_d = 3 pi mu d v
    Di Felice:  F_d = 1/2 C_D rho_f (pi d^2 / 4) v^2,  C_D = (0.63 + 4.8 / sqrt(Re))^2  (eps = 1)
Bounds: terminal velocity (mean of the last quarter) within 3% (the issue's bound: the coupling's
pressure gradient, wetted fraction and sub-cycled implicit drag must add no more than that), and
the whole history within 3% of the terminal velocity (RMS). Two-way: the grain drags its own
water along and settles faster than the ODE says (the known self-induced velocity of unresolved
coupling, about d / h_c); reported, and bounded to lie between 1x and 1.5x the one-way value.
"""
import os
import sys
from pathlib import Path

import numpy as np

# The sphdem tree: from RunFunctions (also for a copy of the case elsewhere), else three levels up.
project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402

rho_f, nu, g, d, rho_s = 1000.0, 1e-6, 9.81, 1e-4, 2500.0
V = np.pi * d**3 / 6
m = rho_s * V


def drag(law, v):
    if law == "Stokes":
        return 3 * np.pi * rho_f * nu * d * v
    Re = max(abs(v) * d / nu, 1e-12)
    cd = (0.63 + 4.8 / np.sqrt(Re)) ** 2
    return 0.5 * cd * rho_f * np.pi * d * d / 4 * abs(v) * v


def ode(law, times):
    """Settling speed (positive down) by RK4 with 1 us steps, sampled at `times`."""
    h, t, v, out = 1e-6, 0.0, 0.0, []
    f = lambda v: ((rho_s - rho_f) * V * g - drag(law, v)) / m
    for target in times:
        while t < target - 1e-12:
            step = min(h, target - t)
            k1 = f(v); k2 = f(v + step / 2 * k1); k3 = f(v + step / 2 * k2); k4 = f(v + step * k3)
            v += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += step
        out.append(v)
    return np.array(out)


def history(case):
    times, speeds = [], []
    for t, data in sphdemPost.series(case, "grain"):
        times.append(t)
        speeds.append(-data["U"][0][1])
    return np.array(times), np.array(speeds)


case = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
failed = False
terminal = {}
print(f"{'run':18s} {'v_t SPH [mm/s]':>15s} {'v_t ODE [mm/s]':>15s} {'error':>8s} {'history RMS':>12s}")
for run, law in (("Stokes.oneWay", "Stokes"), ("DiFelice.oneWay", "DiFelice"), ("DiFelice.twoWay", "DiFelice")):
    t, v = history(case / run)
    reference = ode(law, t)
    late = t >= 0.75 * t[-1]
    vt, vt_ref = v[late].mean(), reference[late].mean()
    error = vt / vt_ref - 1
    rms = np.sqrt(np.mean((v - reference) ** 2)) / vt_ref
    terminal[run] = vt
    print(f"{run:18s} {1e3 * vt:15.4f} {1e3 * vt_ref:15.4f} {100 * error:7.2f}% {100 * rms:11.2f}%")
    bound = 0.03 if run.endswith("oneWay") else None
    sphdemPost.record(case, f"terminal velocity {run}", abs(error), bound, "relative")
    sphdemPost.record(case, f"history rms {run}", rms, bound, "relative")
    if run.endswith("oneWay") and (abs(error) > 0.03 or rms > 0.03):
        print(f"FAILED: {run} off the ODE by more than 3%")
        failed = True
ratio = terminal["DiFelice.twoWay"] / terminal["DiFelice.oneWay"]
print(f"two-way / one-way terminal velocity: {ratio:.3f} (the water dragged along by the grain's own reaction)")
sphdemPost.record(case, "two-way / one-way terminal velocity", ratio, 1.5, "", lower=1.0)
if not 1.0 <= ratio <= 1.5:
    print("FAILED: two-way settling outside [1, 1.5] of one-way")
    failed = True
sys.exit(1 if failed else 0)
