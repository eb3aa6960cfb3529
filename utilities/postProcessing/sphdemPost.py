"""Reading sphdem results from Python (Debian's python3 with python3-vtk9): the VTK/<set>.pvd
series and the point data of each .vtp, with the same VTK readers ParaView uses.

    import sphdemPost
    for t, data in sphdemPost.series("case", "water"):
        x, p = data["position"], data["p"]
"""
import re
from pathlib import Path

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read_vtp(path):
    """Point positions and every point-data array of one .vtp file, as numpy arrays."""
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    poly = reader.GetOutput()
    if poly is None or poly.GetPoints() is None:
        raise RuntimeError(f"{path}: not a readable VTK PolyData file")
    data = {"position": vtk_to_numpy(poly.GetPoints().GetData()).copy()}
    point_data = poly.GetPointData()
    for i in range(point_data.GetNumberOfArrays()):
        array = point_data.GetArray(i)
        data[array.GetName()] = vtk_to_numpy(array).copy()
    return data


def series(case, particle_set):
    """(time, data) for every entry of VTK/<set>.pvd, in time order."""
    vtk_dir = Path(case) / "VTK"
    text = (vtk_dir / f"{particle_set}.pvd").read_text()
    entries = [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]
    for t, f in sorted(entries):
        yield t, read_vtp(vtk_dir / f)


def latest(case, particle_set):
    """(time, data) of the last entry of the series."""
    return list(series(case, particle_set))[-1]


def write_csv(path, header, columns, source):
    """A CSV with a comment line naming its source, then a header and the columns."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = np.column_stack(columns)
    with open(path, "w") as f:
        f.write(f"# {source}\n{header}\n")
        np.savetxt(f, rows, delimiter=",", fmt="%.6g")
