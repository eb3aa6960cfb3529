"""hydrostaticTank validation bounds (pressure L2 error, the largest of the times from 0.1 s, below 2%
of rho g H with the corrected pressure gradient and 1.5% with the default conservative one; free-surface
drift below 0.5 dx; largest velocity below 1% and 5% of sqrt(g H); the function objects' medians):
the tutorial's own post-processing, run with --check on both runs of the copy that runCase.sh ran."""
import subprocess
import sys
from pathlib import Path

case = Path(sys.argv[1])
script = Path(__file__).resolve().parents[2] / "tutorials" / "hydrostaticTank" / "postProcess.py"
sys.exit(max(subprocess.call([sys.executable, str(script), str(c), "--check"]) for c in (case, case / "corrected")))
