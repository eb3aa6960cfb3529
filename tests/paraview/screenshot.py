"""Run by pvpython: renders a case's ParaView state script (VTK/<case>.py, written by isphDem) as
a user would open it, saves a screenshot, and fails unless the picture shows something: at least
5% of its pixels off the background colour (the gate collapse's water, beads and walls: 15%).
Usage: pvpython --force-offscreen-rendering screenshot.py <state script> <png>"""
import os
import sys

# pvpython puts the system's dist-packages (python3-vtk9's vtkmodules) before PYTHONPATH:
# ParaView's own modules must come first.
system = [p for p in sys.path if os.path.realpath(p) == "/usr/lib/python3/dist-packages"]
sys.path = [p for p in sys.path if p not in system] + system[:1]
from paraview.simple import GetActiveView, SaveScreenshot  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy  # noqa: E402

state, out = os.path.abspath(sys.argv[1]), sys.argv[2]
exec(compile(open(state).read(), state, "exec"), {"__file__": state, "__name__": "__main__"})
SaveScreenshot(out, GetActiveView(), ImageResolution=[800, 500])
reader = vtkPNGReader()
reader.SetFileName(out)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
colours, counts = numpy.unique(pixels, axis=0, return_counts=True)
shown = 1 - counts.max() / len(pixels)  # the background is the commonest colour
print(f"rendered {state} -> {out}: {100 * shown:.1f}% of the pixels show the case")
if shown < 0.05:
    print(f"{out}: the state script shows (nearly) nothing")
    os._exit(1)  # sys.exit crashes pvpython 5.11 at teardown
