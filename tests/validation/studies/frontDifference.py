"""The Martin & Moyce dam break's front (the farthest particle, from the front function object)
of a run against a reference run, for 1 <= T <= 3 (T = t sqrt(2g/a)), in units of a: 'rms, max |
E' with E the water's kinetic plus potential energy per metre at the last write time.
Usage: frontDifference.py REFERENCE_CASE CASE"""
import os
import sys
from pathlib import Path

project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else Path(__file__).resolve().parents[3]
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import numpy as np
import sphdemPost

a, g = 0.05715, 9.81


def front(case):
    f = sphdemPost.function_object(case, "front")
    return f["Time"] * np.sqrt(2 * g / a), f["max"] / a


T, Z = front(sys.argv[2])
inRange = (T >= 1) & (T <= 3)
difference = Z[inRange] - np.interp(T[inRange], *front(sys.argv[1]))
energy = sphdemPost.mechanical_energy(sphdemPost.latest(sys.argv[2], "water")[1], g)
print(f"{np.sqrt(np.mean(difference ** 2)):.4f}, {np.max(np.abs(difference)):.4f} | {energy:.4f}")
