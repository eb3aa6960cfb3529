"""Reads a .vtp with VTK's XML reader (the one ParaView uses) and prints what it holds as JSON:
point count, bounds, and per array its components and the sum of its values."""
import json
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy

reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
poly = reader.GetOutput()
out = {"points": poly.GetNumberOfPoints(), "verts": poly.GetNumberOfVerts(), "arrays": {}}
if poly.GetNumberOfPoints():
    out["pointSum"] = vtk_to_numpy(poly.GetPoints().GetData()).sum(axis=0).tolist()
data = poly.GetPointData()
for i in range(data.GetNumberOfArrays()):
    a = data.GetArray(i)
    values = vtk_to_numpy(a)
    out["arrays"][a.GetName()] = {"components": a.GetNumberOfComponents(),
                                  "sum": values.sum(axis=0).tolist(), "type": a.GetDataTypeAsString()}
json.dump(out, sys.stdout)
