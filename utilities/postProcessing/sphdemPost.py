"""Reading sphdem results from Python (Debian's python3 with python3-vtk9): the VTK/<set>.pvd
series and the point data of each .vtp, with the same VTK readers ParaView uses, and the
function objects' files postProcessing/<name>/<startTime>/<name>.dat.

    import sphdemPost
    for t, data in sphdemPost.series("case", "water"):
        x, p = data["position"], data["p"]
    front = sphdemPost.function_object("case", "waterFront")  # {"Time": ..., "front": ..., "max": ...}
    mass = sphdemPost.open_boundaries("case")  # {"sea": array of (t, total kg in), "farEnd": ...}
    dx = sphdemPost.spacing("case", "water")  # the lattice spacing the set was made with
    sphdemPost.record("case", "front error", 0.031, bound=0.05)  # for tests/validation/Allrun
    sphdemPost.record("case", "discharge coefficient", 0.92, bound=1.0, lower=0.8)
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


def series_entries(case, particle_set):
    """(time, file name in VTK/) for every entry of VTK/<set>.pvd, in time order."""
    text = (Path(case) / "VTK" / f"{particle_set}.pvd").read_text()
    return sorted((float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text))


def series(case, particle_set, progress=False):
    """(time, data) for every entry of VTK/<set>.pvd, in time order; with progress, a line
    "reading k/N" for each time as it is read."""
    entries = series_entries(case, particle_set)
    for k, (t, f) in enumerate(entries, 1):
        if progress:
            print(f"  reading {particle_set} {k}/{len(entries)}: t = {t:g} s", flush=True)
        yield t, read_vtp(Path(case) / "VTK" / f)


def latest(case, particle_set):
    """(time, data) of the last entry of the series."""
    return list(series(case, particle_set))[-1]


def mechanical_energy(water, g=9.81, up=1):
    """The water's kinetic plus potential energy (per metre in 2D), the height along axis up."""
    return np.sum(water["mass"] * (0.5 * np.sum(water["U"] ** 2, axis=1) + g * water["position"][:, up]))


def function_object(case, name):
    """The columns of a function object by their header's names (with "Time"), over all its
    start-time folders (a restarted run writes a new one; where they overlap the later wins)."""
    folders = sorted(Path(case, "postProcessing", name).iterdir(), key=lambda p: float(p.name))
    columns, rows = None, []
    for folder in folders:
        lines = (folder / f"{name}.dat").read_text().splitlines()
        columns = lines[[k for k, line in enumerate(lines) if line.startswith("#")][-1]].lstrip("# ").split("\t")
        data = np.atleast_2d(np.loadtxt(folder / f"{name}.dat", comments="#"))
        if data.size:
            rows = [r for r in rows if r[0] < data[0, 0] - 1e-12] + list(data)
    table = np.array(rows)
    return {c: table[:, k] for k, c in enumerate(columns)}


def open_boundaries(case, log="log.isphDem"):
    """The running totals of mass [kg; 2D kg/m] through each inlet and outlet, from the solver's
    log lines "Inlets: sea 10 particles, 1 kg (total 5.3 kg) at 0.25 m/s" and "Outlets: ...": per
    zone name an array of rows (time of the step, total, the buffer's velocity [m/s]: nan for an
    outlet). The total grows by a whole buffer layer at a time; velocity x depth is the inflow's
    discharge without that graininess. The open boundaries act at the start of a step, so a row
    stamped t (the step's end) holds what they did to the water of the step before."""
    totals, time = {}, None
    zone = re.compile(r"(\S+) \d+ particles, \S+ kg \(total (\S+) kg\)(?: at (\S+) m/s)?")
    for line in (Path(case) / log).read_text().splitlines():
        if line.startswith("Time = "):
            time = float(line.split()[2])
        elif time is not None and (line.startswith("Inlets:") or line.startswith("Outlets:")):
            for name, total, velocity in zone.findall(line.split(":", 1)[1]):
                totals.setdefault(name, []).append((time, float(total), float(velocity) if velocity else np.nan))
    return {name: np.array(rows) for name, rows in totals.items()}


def running_mean(t, values, width):
    """The mean of values over [t - width/2, t + width/2] at each sample, time-weighted
    (trapezoids), the window shortened at the ends."""
    cumulative = np.concatenate([[0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(t))])
    lo, hi = np.clip(t - width / 2, t[0], t[-1]), np.clip(t + width / 2, t[0], t[-1])
    return (np.interp(hi, t, cumulative) - np.interp(lo, t, cumulative)) / (hi - lo)


def scatter(t, values, width):
    """How a sampled signal scatters from sample to sample: the standard deviation of the samples
    about their running mean over `width` (in t's units), over the samples at least width/2 from
    either end (where the window is whole)."""
    inside = (t >= t[0] + width / 2 - 1e-12) & (t <= t[-1] - width / 2 + 1e-12)
    return float(np.std((values - running_mean(t, values, width))[inside]))


def wall_time_per_phase(log):
    """(steps, {phase: seconds}) of a solver log: the steps it took ("Time = " lines) and its
    closing "Wall time per phase" table, "total" included."""
    text = Path(log).read_text()
    steps = len(re.findall(r"^Time = ", text, re.M))
    table = text.rsplit("Wall time per phase", 1)[1] if "Wall time per phase" in text else ""
    rows = re.findall(r"^    ([a-zA-Z][a-zA-Z ]*?)\s{2,}([0-9.]+)", table, re.M)
    return steps, {name: float(seconds) for name, seconds in rows if name != "phase"}


def write_csv(path, header, columns, source):
    """A CSV with a comment line naming its source, then a header and the columns."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = np.column_stack(columns)
    with open(path, "w") as f:
        f.write(f"# {source}\n{header}\n")
        np.savetxt(f, rows, delimiter=",", fmt="%.6g")


def spacing(case, particle_set):
    """The lattice spacing [m] a set was made with (the entry createParticles writes in
    0/<set>/setProperties), so that a check holds at any resolution."""
    text = (Path(case) / "0" / particle_set / "setProperties").read_text()
    found = re.search(r"^spacing\s+(\S+);", text, re.MULTILINE)
    if not found:
        raise ValueError(f"{case}/0/{particle_set}/setProperties: no 'spacing' entry")
    return float(found.group(1))


def entry(dictionary, name):
    """The value of an entry (a/b/c for sub-dictionaries) of a case's dictionary, as text, read
    by the project's own parser (sphdemDictionary -value), macros expanded."""
    import subprocess
    project = Path(__file__).resolve().parents[2]
    return subprocess.run([str(project / "platforms" / "bin" / "sphdemDictionary"), str(dictionary), "-entry", name, "-value"],
                          check=True, capture_output=True, text=True).stdout.strip()


def record(case, quantity, value, bound=None, unit="", lower=None):
    """Records one measured error (and the bounds a check holds it to: at most `bound`, at
    least `lower`, if given; an error without `lower` is bounded in magnitude) in
    <case>/postProcessing/validation.csv, the table tests/validation/Allrun collects into its
    report: every number of the report comes from the script that measured it. A quantity
    measured again (a script run twice) replaces its row."""
    path = Path(case) / "postProcessing" / "validation.csv"
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = [line for line in path.read_text().splitlines()[2:] if line.split(",")[0] != quantity] if path.exists() else []
    number = lambda v: "" if v is None else f"{v:.6g}"
    rows.append(f"{quantity},{value:.6g},{number(bound)},{unit},{number(lower)}")
    path.write_text("# sphdem validation measures: quantity, value, upper and lower bound (empty: none), unit\n"
                    "quantity,value,bound,unit,lower\n" + "\n".join(rows) + "\n")


def recorded(case):
    """The rows record() wrote in a case and its sub-cases: (quantity, value, bound, unit, lower),
    a bound that is not set None."""
    rows = []
    for path in sorted(Path(case).glob("**/postProcessing/validation.csv")):
        for line in path.read_text().splitlines()[2:]:
            quantity, value, bound, unit, lower = line.split(",")
            rows.append((quantity, float(value), float(bound) if bound else None, unit, float(lower) if lower else None))
    return rows
