"""Bad-input suite: every line of `corpus` breaks one input of a good case (coupled/ or porous/)
and runs the program that reads it. A broken input must give one clear error that names the file
(with the line, where the input has lines) and the entry, exit non-zero, and leave the time
directories already written as they were (each file's bytes). A misspelt optional keyword must
run on with a warning that names the keyword meant.

Usage: run.py <work dir> [name filter]     (ctest: tests/badInput, label badInput)"""
import hashlib
import os
import random
import re
import shutil
import subprocess
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
work = Path(sys.argv[1]).resolve()
only = sys.argv[2] if len(sys.argv) > 2 else ""
project = Path(os.environ["SPHDEM_PROJECT_DIR"]) if "SPHDEM_PROJECT_DIR" in os.environ else here.parents[1]
env = dict(os.environ, PATH=f"{project / 'platforms' / 'bin'}:{os.environ['PATH']}")


def run(program, case, *args):
    p = subprocess.run([program, "-case", str(case), *args], capture_output=True, text=True, env=env)
    return p.returncode, p.stdout + p.stderr


def is_time(p):
    return p.is_dir() and re.fullmatch(r"[0-9.e+-]+", p.name) is not None


def time_dirs(case):
    return sorted((p for p in case.iterdir() if is_time(p)), key=lambda p: float(p.name))


def snapshot(case):
    """Every file of every time directory, by its bytes."""
    return {str(f.relative_to(case)): hashlib.sha1(f.read_bytes()).hexdigest()
            for t in time_dirs(case) for f in t.rglob("*") if f.is_file()}


def prepare(base):
    """The good case with the times 0 (createParticles) and two steps of isphDem written."""
    case = work / "prepared" / base
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(here / base, case)
    steps = [["createParticles"]] + ([["setPorosity"]] if (case / "system" / "setPorosityDict").exists() else [])
    for program in steps + [["sphdemDictionary", "system/controlDict", "-entry", "endTime", "-set", "0.0002"], ["isphDem"],
                            ["sphdemDictionary", "system/controlDict", "-entry", "endTime", "-set", "0.0006"]]:
        status, out = run(program[0], case, *program[1:])
        if status != 0:
            sys.exit(f"the good case {base} fails in {program[0]}:\n{out[-2000:]}")
    return case


def dictionary(case, *args):
    status, out = run("sphdemDictionary", case, *args)
    if status != 0:
        sys.exit(f"sphdemDictionary {' '.join(args)} failed:\n{out}")
    return out.strip()


def line_of(path, pattern):
    """The line (1-based) of the one line matching `pattern`, or 0 if none or several do."""
    hits = [i + 1 for i, text in enumerate(path.read_text(errors="replace").splitlines()) if re.search(pattern, text)]
    return hits[0] if len(hits) == 1 else 0


def mutate(case, file, action, argument):
    """Breaks `file` of `case`; returns the line the error must name (0: none to name)."""
    path = case / file
    key = lambda entry: re.escape(entry.split("/")[-1])
    if action == "set":
        entry, value = argument.split(" ", 1)
        dictionary(case, file, "-entry", entry, "-set", value)
        return line_of(path, rf"\b{key(entry)}\b.*{re.escape(value)}")
    if action == "remove":
        dictionary(case, file, "-entry", argument, "-remove")
        return 0
    if action == "rename":  # a misspelt keyword: the entry moved to another name
        entry, new = argument.split(" ")
        value = dictionary(case, file, "-entry", entry, "-value")
        dictionary(case, file, "-entry", entry, "-remove")
        parent = entry.rsplit("/", 1)[0] + "/" if "/" in entry else ""
        dictionary(case, file, "-entry", parent + new, "-set", value)
        return line_of(path, rf"\b{re.escape(new)}\b")
    if action == "replace":
        old, new = argument.split(" => ")
        text = path.read_text()
        if old not in text:
            sys.exit(f"corpus: '{old}' is not in {file}")
        path.write_text(text.replace(old, new, 1))
        return line_of(path, re.escape(new)) if new else 0
    if action == "truncate":
        data = path.read_bytes()
        path.write_bytes(data[: int(len(data) * float(argument))])
        return 0
    if action == "garbage":
        path.write_bytes(random.Random(file).randbytes(int(argument)))
        return 0
    if action == "scramble":  # random bytes inside the data, the size kept (a damaged disk block)
        fraction, count = argument.split(" ")
        data = bytearray(path.read_bytes())
        at = int(len(data) * float(fraction))
        data[at:at + int(count)] = random.Random(file).randbytes(int(count))
        path.write_bytes(bytes(data))
        return 0
    if action == "uniform":  # every value of a native field set to one: an ascii N{value} body
        data = path.read_bytes()
        close = data.index(b"}", data.index(b"FoamFile")) + 1
        count = re.match(rb"(?:\s|//[^\n]*)*(\d+)", data[close:]).group(1).decode()  # past the banner comment
        path.write_text(data[:close].decode().replace("binary", "ascii") + f"\n\n{count}{{{argument}}}\n")
        return 0
    if action == "delete":
        path.unlink()
        return 0
    sys.exit(f"corpus: unknown action '{action}' (valid: set remove rename replace truncate garbage scramble uniform delete)")


def check(name, program, file, line, expected, status, out, before, after):
    problems = []
    shown = file.replace("LATEST", r"[0-9.e+-]+")
    if expected[0] == "warn":
        if status != 0:
            problems.append(f"exit status {status}: a misspelt optional keyword must only warn")
        warnings = [text for text in out.splitlines() if "Warning" in text]
        meant = [text for text in warnings if all(e in text for e in expected[1:])]
        if not meant:
            problems.append(f"no warning holding {expected[1:]}")
        if len(meant) > 1:
            problems.append(f"the warning is given {len(meant)} times, not once")
        if warnings and line and not re.search(rf"{shown}:{line}\b", "\n".join(warnings)):
            problems.append(f"the warning does not name {file}:{line}")
        return problems
    if status == 0:
        problems.append("exit status 0")
    if out.count("FATAL ERROR") != 1:
        problems.append(f"{out.count('FATAL ERROR')} fatal errors, not one")
    for crash in ("what():", "Segmentation", "terminate called", "AddressSanitizer", "runtime error:", "Aborted"):
        if crash in out:
            problems.append(f"a crash ('{crash}'), not a clear error")
    message = out.split("FATAL ERROR", 1)[-1]
    if not re.search(shown, message):
        problems.append(f"the error does not name the file {file}")
    if line and "@noline" not in expected and not re.search(rf"{shown}:{line}\b", message):
        problems.append(f"the error does not name the line {file}:{line}")
    for e in expected:
        if e != "@noline" and e not in message:
            problems.append(f"the error does not say '{e}'")
    if before != after:
        changed = sorted(set(before.items()) ^ set(after.items()))
        problems.append(f"the time directories changed: {changed[:3]}")
    return problems


corpus = [line for line in (here / "corpus").read_text().splitlines() if line.strip() and not line.startswith("#")]
prepared = {}
failed = 0
for entry in corpus:
    fields = [f.strip() for f in entry.split("|")]
    if len(fields) != 5:
        sys.exit(f"corpus: expected 'name | program | file | action argument | expected; ...', found: {entry}")
    name, program, file, mutation, expected = fields
    if only and only not in name:
        continue
    base = "porous" if name.startswith("porous") else "coupled"
    if base not in prepared:
        prepared[base] = prepare(base)
    case = work / "cases" / name
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(prepared[base], case)
    latest = time_dirs(case)[-1].name
    action, _, argument = mutation.partition(" ")
    line = mutate(case, file.replace("LATEST", latest), action, argument)
    before = snapshot(case)
    status, out = run(program, case)
    problems = check(name, program, file, line, [e.strip() for e in expected.split(";")], status, out, before, snapshot(case))
    message = out.split("FATAL ERROR:", 1)[-1].strip().splitlines()[0] if "FATAL ERROR:" in out else \
        next((text for text in out.splitlines() if "Warning" in text), "(no message)")
    print(f"{'FAILED' if problems else 'ok':6s} {name:28s} {message[:150]}")
    for p in problems:
        print(f"       - {p}")
    failed += bool(problems)
print(f"bad-input suite: {len(corpus) - failed if not only else 'filtered'} passed, {failed} failed")
sys.exit(1 if failed else 0)
