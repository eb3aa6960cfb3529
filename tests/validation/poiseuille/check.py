"""Plane Poiseuille flow against u(y) = F/(2 nu) y (L - y): the velocity profile (the mean over each
layer of particles, one spacing thick) must stay within 2% of u_max = F L^2/(8 nu) of the exact
profile (the issue's bound; a missing wall layer or a viscous operator off by its lattice error of
4% breaks it). The scatter of single particles about the profile is reported too."""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

case = Path(sys.argv[1])
F, nu, L = 0.008, 1e-4, 0.01
t, water = sphdemPost.latest(case, "water")
y, ux = water["position"][:, 1], water["U"][:, 0]
exact = F / (2 * nu) * y * (L - y)
umax = F * L * L / (8 * nu)
dx = np.sqrt(water["mass"][0] / 1000.0)
layer = np.floor(y / dx).astype(int)
profile = [(np.mean(y[layer == k]), np.mean(ux[layer == k])) for k in np.unique(layer)]
error = max(abs(u - F / (2 * nu) * yk * (L - yk)) for yk, u in profile) / umax
scatter = np.max(np.abs(ux - exact)) / umax
print(f"Poiseuille at t = {t:g} s, {len(profile)} layers: profile error {100 * error:.2f}% of u_max = {umax:g} m/s; "
      f"single particles scatter up to {100 * scatter:.1f}%")
sphdemPost.record(case, "profile", error, 0.02, "relative")
sphdemPost.record(case, "single-particle scatter", scatter, None, "relative")
sys.exit(0 if error < 0.02 else "Poiseuille profile off by more than 2%")
