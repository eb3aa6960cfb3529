"""damBreak: the particles (a water column a x 2a at spacing a/40 in an open tank with three wall
layers, read back through VTK/<set>.pvd as ParaView would), then the validation of the run."""
import re
import sys
from pathlib import Path

import vtk

case = Path(sys.argv[1])
counts = {}
for pvd in ("water", "walls"):
    text = (case / "VTK" / f"{pvd}.pvd").read_text()
    files = re.findall(r'file="([^"]+)"', text)
    assert files, f"{pvd}.pvd lists no dataset"
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(case / "VTK" / files[0]))
    reader.Update()
    counts[pvd] = reader.GetOutput().GetNumberOfPoints()
# 40 x 80 particles fill the column exactly (its faces lie on lattice planes).
assert counts["water"] == 40 * 80, counts
# Three layers below 320 columns plus 3 + 3 corner columns, and 160 rows on each side, less the
# two outermost corner points that lie farther than three spacings from the tank.
assert counts["walls"] == 3 * 326 + 2 * 3 * 160 - 2, counts
print("damBreak particles:", counts)

# The copy's Allrun (run in a scratch folder with etc/bashrc sourced) left its picture.
png = case / "postProcessing" / "damBreak" / "damBreak.png"
assert png.is_file() and png.stat().st_size > 10000, f"{png}: the Allrun of a copied tutorial wrote no picture"

# The validation of the run itself: front within 5% after the best constant time shift for
# 1 <= T <= 3, and the water off the free surface keeps its volume within 1%.
import subprocess
script = Path(__file__).resolve().parents[2] / "tutorials" / "damBreak" / "postProcess.py"
sys.exit(subprocess.call([sys.executable, str(script), str(case), "--check"]))
