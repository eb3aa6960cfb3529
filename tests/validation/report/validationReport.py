"""tests/validation/Allrun: runs the validation studies (studies.py) and writes their report.

    tests/validation/Allrun                  every study at every resolution: report/README.md
    tests/validation/Allrun -quick           one resolution of each (studies.py: `quick`), to
                                             report/quick/README.md; exits non-zero if a run fails
                                             or breaks a bound
    tests/validation/Allrun -study A -study B  only these studies (the others' last results stay)
    tests/validation/Allrun -report [-quick] rewrites the report from the results, running nothing

Each run is a copy of the case in build/validation/<flavour>/<study>/<resolution>/ (kept, for
ParaView). A study's results go to report[/quick]/data/<study>.json the moment it ends; the
README and the plots (report[/quick]/<study>.png, error against wall time) are written from all
the JSON files, so every number in them comes from the run that produced it.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

here = Path(__file__).resolve().parent
project = here.parents[2]
sys.path.insert(0, str(here))
sys.path.insert(0, str(project / "utilities" / "postProcessing"))
import sphdemPost  # noqa: E402
from studies import STUDIES  # noqa: E402

python = "/usr/bin/python3"


def solver_costs(case):
    """Wall time per phase summed over every isphDem run of a case (its log.isphDem and those of
    its sub-cases), the steps they took and how many runs; phases in the order the logs list them."""
    phases, steps, runs = {}, 0, 0
    for log in sorted(case.glob("**/log.isphDem")):
        taken, table = sphdemPost.wall_time_per_phase(log)
        runs += 1
        steps += taken
        for name, seconds in table.items():
            phases[name] = phases.get(name, 0.0) + seconds
    return phases, steps, runs


def particle_counts(case):
    """Particles per kind (fluid, wall, grain) that createParticles made for the case, summed over
    its sub-cases that made their own (granularCollapse's columns)."""
    counts = {}
    for log in sorted(case.glob("**/log.createParticles")):
        for _name, n, kind in re.findall(r"^Set (\S+): (\d+) (\w+) particles", log.read_text(), re.M):
            counts[kind] = counts.get(kind, 0) + int(n)
    return counts


def failure(case):
    """The first error message of a failed run (from its logs), else the end of its Allrun log."""
    for log in sorted(case.glob("**/log.*")):
        text = log.read_text(errors="replace")
        if "FATAL ERROR" in text:
            return f"{log.relative_to(case)}:\n" + text[max(0, text.index("FATAL ERROR") - 13):].strip()[:1500]
    return (case / "log.Allrun").read_text(errors="replace")[-1500:]


def run_one(study, resolution, work, quick):
    """Runs the case at one resolution; returns what the report shows of it."""
    case = work / Path(study.source).name
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    shutil.copytree(project / study.source, case)
    env = dict(os.environ, SPHDEM_PROJECT_DIR=str(project))

    def shell(command, log):
        with open(case / log, "w") as out:
            return subprocess.run(["bash", "-c", command], cwd=case, env=env, stdout=out, stderr=subprocess.STDOUT).returncode
    shell("./Allclean", "log.Allclean")
    for (file, entry), value in {**study.common, **resolution.edits, **(study.quickEdits if quick else {})}.items():
        subprocess.run([str(project / "platforms" / "bin" / "sphdemDictionary"), file, "-entry", entry,
                        "-set", f"{value:.10g}" if isinstance(value, float) else str(value)],
                       cwd=case, check=True, stdout=subprocess.DEVNULL)
    start = time.time()
    status = shell(study.run, "log.Allrun")
    wall = time.time() - start
    if study.check:
        status = shell(f"{python} {project / study.check} .", "log.check") or status
    phases, steps, runs = solver_costs(case)
    measures = [{"quantity": q, "value": v, "bound": b, "unit": u, "lower": lo} for q, v, b, u, lo in sphdemPost.recorded(case)]
    result = {"label": resolution.label, "case": str(case.relative_to(project)), "status": status, "wall": wall, "steps": steps,
              "runs": runs, "phases": phases, "counts": particle_counts(case), "measures": measures}
    # A run that failed without breaking a recorded bound failed for a reason the report must show.
    if status != 0 and not any(broken(m) for m in measures):
        result["failure"] = failure(case)
    return result


def self_convergence(study, results):
    """Largest difference of each series value to the finest run's, over the times both reached."""
    spec = study.selfConvergence
    if spec is None or len(results) < 2:
        return

    def table(result):
        path = project / result["case"] / spec.csv
        if not path.exists():
            return None
        header = [l for l in path.read_text().splitlines() if not l.startswith("#")][0].split(",")
        data = np.loadtxt(path, delimiter=",", comments="#", skiprows=2, ndmin=2)
        return {name: data[:, header.index(name)] for name in spec.columns}

    finest = table(results[-1]) if not results[-1].get("failure") else None
    for result in results[:-1]:
        mine = table(result)
        if mine is None or finest is None:
            continue
        t_name, *names = spec.columns
        begin = max(mine[t_name][0], finest[t_name][0])
        end = min(mine[t_name][-1], finest[t_name][-1])
        shared = (mine[t_name] >= begin - 1e-9) & (mine[t_name] <= end + 1e-9)
        if not shared.any():
            continue
        for name in names:
            reference = np.interp(mine[t_name][shared], finest[t_name], finest[name])
            difference = np.nanmax(np.abs(mine[name][shared] - reference))
            result["measures"].append({"quantity": f"{name}: largest difference to {results[-1]['label']}",
                                       "value": float(difference), "bound": None, "unit": spec.unit})


def broken(m):
    """Whether a measure breaks its bounds: |value| above `bound`, or, with `lower`, outside [lower, bound]."""
    if m.get("lower") is not None:
        return not m["lower"] <= m["value"] <= (m["bound"] if m["bound"] is not None else float("inf"))
    return m["bound"] is not None and not abs(m["value"]) <= m["bound"]


def format_bound(m):
    if m.get("lower") is not None:
        return f"at least {format_value(m['lower'], m['unit'])}" if m["bound"] is None else \
            f"{format_value(m['lower'], m['unit'])} to {format_value(m['bound'], m['unit'])}"
    return format_value(m["bound"], m["unit"]) if m["bound"] is not None else ""


def format_value(value, unit):
    if unit == "relative":
        return f"{100 * value:.3g}%"
    return f"{value:.3g}" + (f" {unit}" if unit else "")


def study_section(study, data, out):
    """The Markdown of one study: the cost table, the errors table and its plot."""
    results = data["results"]
    lines = [f"## {study.title}", "", f"Case `{study.source}`; reference: {study.reference}. {study.notes}".rstrip(), "",
             f"Run {data['date']} on {data['machine']}, sphdem {data['commit']}.", ""]
    phases = []
    for r in results:
        phases += [p for p in r["phases"] if p not in phases and p not in ("total",)]
    columns = ["resolution", "water", "walls", "grains", "solver runs", "steps", "wall time [s]"] + phases
    lines += ["| " + " | ".join(columns) + " |", "|---" * len(columns) + "|"]
    for r in results:
        c = r["counts"]
        lines.append(f"| {r['label']} | {c.get('fluid', 0)} | {c.get('wall', 0)} | {c.get('grain', 0)} | {r['runs']} | "
                     f"{r['steps']} | {r['wall']:.1f} |" + "".join(f" {r['phases'].get(p, 0):.1f} |" for p in phases))
    lines += ["", "Wall time: the whole run (particles, solver runs, post-processing); the phases: the solvers' own "
              "timers, in seconds, summed over the case's solver runs.", ""]
    quantities = []
    for r in results:
        quantities += [m["quantity"] for m in r["measures"] if m["quantity"] not in quantities]
    lines += ["| error | bound | " + " | ".join(r["label"] for r in results) + " |", "|---" * (2 + len(results)) + "|"]
    for q in quantities:
        cells, bound = [], ""
        for r in results:
            m = next((m for m in r["measures"] if m["quantity"] == q), None)
            if m is None:
                cells.append("")
                continue
            cells.append(format_value(m["value"], m["unit"]) + (" **(out)**" if broken(m) else ""))
            bound = format_bound(m) or bound
        lines.append(f"| {q} | {bound} | " + " | ".join(cells) + " |")
    failed = [r for r in results if r.get("failure")]
    for r in failed:
        lines += ["", f"**{r['label']} failed** (exit {r['status']}); the end of its log:", "", "```",
                  r["failure"], "```"]
    if plot(study, results, out / f"{study.name}.png"):
        lines += ["", f"![{study.title}: error against wall time]({study.name}.png)"]
    return lines + [""]


def plot(study, results, path):
    """Log-log plots of the study's plotted errors (and self-convergence) against wall time, one
    panel per unit, so that errors of different units never share an axis."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = list(study.plot) + [m["quantity"] for m in results[0]["measures"] if "largest difference" in m["quantity"]]
    curves = {}  # unit -> [(name, points)]
    for name in names:
        points = [(r["wall"], abs(m["value"]), r["label"]) for r in results for m in r["measures"]
                  if m["quantity"] == name and m["value"] != 0]
        units = {m["unit"] for r in results for m in r["measures"] if m["quantity"] == name}
        if len(points) >= 2:
            curves.setdefault(units.pop() if units else "", []).append((name, points))
    if not curves:
        return False
    fig, axes = plt.subplots(1, len(curves), figsize=(6 * len(curves), 4), squeeze=False)
    for ax, (unit, drawn) in zip(axes[0], curves.items()):
        for name, points in drawn:
            wall, error, _ = zip(*points)
            ax.loglog(wall, error, "o-", label=name)
            for w, e, label in points:
                ax.annotate(label, (w, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.set_xlabel("wall time [s] (2 cores)")
        ax.set_ylabel("relative error [-]" if unit in ("", "relative") else f"error [{unit}]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(study.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def write_report(out, quick, only=()):
    """Writes README.md and the plots from every study's results; returns the failures of the
    studies in `only` (all if empty)."""
    lines = ["# sphdem validation report" + (" (quick: one resolution per study)" if quick else ""), "",
             "Written by `tests/validation/Allrun" + (" -quick" if quick else "") + "` from the runs it made "
             "(their results: `data/<study>.json`, their cases: `build/validation/`). Each study runs one case of "
             "the validation ladder at several resolutions; its errors are the ones the case's own scripts "
             "measure and bound. The bounds are written for one resolution, the one the test suite and "
             "the quick flavour run (a coarser one may break them, and the table shows by how much); a value "
             "marked **(out)** breaks its bound. Errors in % are relative (to the scale their script "
             "names); `dx` is the particle spacing.", ""]
    failures = []
    for study in STUDIES:
        path = out / "data" / f"{study.name}.json"
        if not path.exists():
            continue
        data = json.loads(path.read_text())
        lines += study_section(study, data, out)
        for r in data["results"]:
            if only and study.name not in only:
                continue
            if r.get("failure"):
                failures.append(f"{study.name} {r['label']}: the run failed")
            failures += [f"{study.name} {r['label']}: {m['quantity']} = {m['value']:.4g} outside its bound {format_bound(m)}"
                         for m in r["measures"] if broken(m)]
    (out / "README.md").write_text("\n".join(lines))
    return failures


def machine():
    cpu = next((l.split(":", 1)[1].strip() for l in Path("/proc/cpuinfo").read_text().splitlines()
                if l.startswith("model name")), "unknown CPU")
    return f"{os.cpu_count()} cores ({cpu}), OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'all')}"


def main(argv):
    quick = "-quick" in argv
    wanted = [argv[k + 1] for k, a in enumerate(argv) if a == "-study" and k + 1 < len(argv)]
    unknown = [w for w in wanted if w not in [s.name for s in STUDIES]]
    if unknown or any(a not in ("-quick", "-study", "-report") and (k == 0 or argv[k - 1] != "-study") for k, a in enumerate(argv)):
        sys.exit(__doc__ + "\nvalid studies: " + " ".join(s.name for s in STUDIES)
                 + (f"\nunknown: {' '.join(unknown)}" if unknown else ""))
    if not (project / "platforms" / "bin" / "isphDem").exists():
        sys.exit(f"sphdem is not built: run {project}/Allwmake first")
    out = here / "quick" if quick else here
    (out / "data").mkdir(parents=True, exist_ok=True)
    if "-report" in argv:
        write_report(out, quick)
        print(f"report: {out / 'README.md'}")
        return
    commit = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=project, capture_output=True, text=True).stdout.strip()
    for study in STUDIES:
        if wanted and study.name not in wanted:
            continue
        resolutions = [study.resolutions[study.quick]] if quick else study.resolutions
        results = []
        for resolution in resolutions:
            print(f"{study.name} {resolution.label} ...", end=" ", flush=True)
            work = project / "build" / "validation" / ("quick" if quick else "full") / study.name / re.sub(r"[^\w.]+", "_", resolution.label)
            results.append(run_one(study, resolution, work, quick))
            r = results[-1]
            print(f"{r['wall']:.0f} s, {r['steps']} steps" + (", FAILED" if r.get("failure") else ""), flush=True)
        self_convergence(study, results)
        data = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "machine": machine(), "commit": commit or "unknown",
                "results": results}
        (out / "data" / f"{study.name}.json").write_text(json.dumps(data, indent=1))
        write_report(out, quick)
    failures = write_report(out, quick, wanted)
    print(f"report: {out / 'README.md'}")
    if failures:
        print("bounds broken:\n  " + "\n  ".join(failures))
        if quick:
            sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
