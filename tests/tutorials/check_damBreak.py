"""damBreak geometry: the water column a x 2a at spacing a/40 and an open tank with three wall
layers, read back through VTK/<set>.pvd as ParaView would."""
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
