"""scourProfile on a known grain bed: hexagonal rows of beads (d = 2 mm) over 0 <= x <= 0.2 m, 10
rows at t = 0; at t = 1 s the rows above the third are gone over 0.08 <= x <= 0.12 (a hole
seven rows deep) and three beads fly 5 d above the hole. The profile must follow the rows' top
(the last row's centre + d/2) away from the hole's edges (to the CSV's 6 digits), the hole's bed
must be its third row's top, seven rows (7 sqrt(3)/2 d) down, and the flying beads must not count. Over
0.16 <= x <= 0.17 the bed is scoured to the floor (y = 0) with one bead flying there: that bin is
bare, at the floor, and the deepest scour (all ten rows). A water series without diameters beside it must not be taken for the grains."""
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

program = Path(sys.argv[1])
d, rows = 2e-3, 10
row_height = np.sqrt(3) / 2 * d


def write_vtp(path, x, arrays):
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.column_stack([x, np.zeros(len(x))]), deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    for name, values in arrays.items():
        a = numpy_to_vtk(values, deep=True)
        a.SetName(name)
        poly.GetPointData().AddArray(a)
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(poly)
    writer.Write()


def bed(hole):
    x = []
    for k in range(rows):
        y = d / 2 + k * row_height
        for i in range(int(0.2 / d)):
            xi = d / 2 + i * d + (k % 2) * d / 2
            if hole and ((k >= 3 and 0.08 <= xi <= 0.12) or 0.16 <= xi <= 0.17):
                continue
            x.append((xi, y))
    if hole:
        x += [(0.095, 0.03), (0.1, 0.031), (0.105, 0.029)]  # flying beads, 5 d above the hole's bottom and more
        x += [(0.166, 0.012)]  # one bead flying over the bare floor
    return np.array(x)


with tempfile.TemporaryDirectory() as tmp:
    case = Path(tmp)
    (case / "VTK").mkdir()
    for name, series in (("beads", [bed(False), bed(True)]), ("water", [np.array([(0.1, 0.05)])] * 2)):
        entries = []
        for k, x in enumerate(series):
            arrays = {"d": np.full(len(x), d)} if name == "beads" else {"p": np.zeros(len(x))}
            write_vtp(case / "VTK" / f"{name}_{k}.vtp", x, arrays)
            entries.append(f'<DataSet timestep="{k}" group="" part="0" file="{name}_{k}.vtp"/>')
        (case / "VTK" / f"{name}.pvd").write_text('<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection>\n'
                                                  + "\n".join(entries) + "\n</Collection></VTKFile>\n")
    run = subprocess.run([sys.executable, str(program), "-case", str(case), "-binWidth", "0.004"], capture_output=True, text=True)
    print(run.stdout, run.stderr)
    assert run.returncode == 0, run.returncode
    profiles = np.loadtxt(case / "postProcessing" / "scourProfile" / "profiles.csv", delimiter=",", comments="#", skiprows=2)
    x, z0, z1 = profiles[:, 0], profiles[:, 1], profiles[:, 2]
    full = (rows - 1) * row_height + d
    scoured = 2 * row_height + d
    away = (x > 0.01) & (x < 0.15) & ((x < 0.07) | (x > 0.13))
    bare = (x > 0.161) & (x < 0.169)
    assert bare.any() and np.all(z1[bare] == 0), z1[bare]
    inside = (x > 0.085) & (x < 0.115)
    assert np.allclose(z0[away], full, rtol=1e-5, atol=0), z0[away]
    assert np.allclose(z1[away], full, rtol=1e-5, atol=0), z1[away]
    assert np.allclose(z1[inside], scoured, rtol=1e-5, atol=0), (z1[inside], scoured)
    t, depth, where = np.loadtxt(case / "postProcessing" / "scourProfile" / "maxScour.csv", delimiter=",", comments="#", skiprows=2)[1]
    assert abs(depth / full - 1) < 1e-5, (depth, full)
    assert 0.16 <= where <= 0.17, where  # the bare bin is the deepest: all ten rows gone
    assert (case / "postProcessing" / "scourProfile" / "scourProfile.png").stat().st_size > 0
    bad = subprocess.run([sys.executable, str(program), "-case", str(case), "-set", "sand"], capture_output=True, text=True)
    assert bad.returncode != 0 and "(there are: beads water)" in bad.stderr, bad.stderr
    assert subprocess.run([sys.executable, str(program), "-help"], capture_output=True, text=True).stdout.count("-region") >= 1
print("scourProfile: all checks passed")
