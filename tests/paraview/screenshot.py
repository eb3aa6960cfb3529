"""Run by pvpython: renders a case's ParaView state script (VTK/<case>.py, written by isphDem) as
a user would open it, saves a screenshot, and fails unless the particles are in the picture: it
is rendered again without scalar bars, and once more with every source hidden as well, and at
least 1% of the pixels must differ between those two (the dam break's column at its start: 2.5%;
the gate collapse's water, beads and walls: 8.5%; a view that shows only a scalar bar: 0).
Usage: pvpython --force-offscreen-rendering screenshot.py <state script> <png>"""
import os
import sys

# pvpython puts the system's dist-packages (python3-vtk9's vtkmodules) before PYTHONPATH:
# ParaView's own modules must come first.
system = [p for p in sys.path if os.path.realpath(p) == "/usr/lib/python3/dist-packages"]
sys.path = [p for p in sys.path if p not in system] + system[:1]
from paraview.simple import GetActiveView, GetDisplayProperties, GetSources, Hide, SaveScreenshot  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy  # noqa: E402

state, out = os.path.abspath(sys.argv[1]), sys.argv[2]
exec(compile(open(state).read(), state, "exec"), {"__file__": state, "__name__": "__main__"})
view = GetActiveView()


def rendered(path):
    SaveScreenshot(path, view, ImageResolution=[800, 500])
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]


rendered(out)
for source in GetSources().values():
    GetDisplayProperties(source, view).SetScalarBarVisibility(view, False)
shown = rendered(out + ".bare.png")
for source in GetSources().values():
    Hide(source, view)
blank = rendered(out + ".bare.png")
os.remove(out + ".bare.png")
share = numpy.any(shown != blank, axis=1).mean()
print(f"rendered {state} -> {out}: the particles cover {100 * share:.1f}% of the picture")
if share < 0.01:
    print(f"{out}: the state script shows (nearly) nothing")
    os._exit(1)  # sys.exit crashes pvpython 5.11 at teardown
