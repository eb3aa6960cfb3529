"""Crash safety checks on the runs of Allrun (interrupt.py made the interrupted ones):

1. killed/ holds every time of uninterrupted/ (written at every step), each byte for byte the
   same: every grain and water field, the contact history, uniform/time. A continued run that
   drifted by one rounding error anywhere would differ in the last bits of a binary field.
2. At least one kill landed in a write (a <time>.tmp was left), the continuation carried contact
   history (pairs and wall contacts at the times it started from), and the VTK series of killed/
   lists the uninterrupted run's times and files, each file present.
3. SIGTERM and SIGINT each ended a run with status 0 and a "Stopped by signal" line after writing
   their time; signalled/ holds the uninterrupted run's write times plus those two, and every time
   the two runs share is byte for byte the same."""
import re
import sys
from pathlib import Path

case = Path(sys.argv[1])
failures = []


def fail(message):
    failures.append(message)
    print("FAILED:", message)


def times(run):
    return {p.name for p in run.iterdir() if p.is_dir() and re.fullmatch(r"[0-9.e+-]+", p.name)}


def files(time_dir):
    return {str(p.relative_to(time_dir)): p for p in time_dir.rglob("*") if p.is_file()}


def compare(reference, run, names):
    """Names of the times whose files differ (or are missing) between the two runs."""
    different = []
    for name in sorted(names, key=float):
        a, b = files(reference / name), files(run / name)
        if a.keys() != b.keys() or any(a[f].read_bytes() != b[f].read_bytes() for f in a):
            different.append(name)
    return different


def report_same(reference, run, names, total, what):
    different = compare(reference, run, names)
    print(f"{run.name}/: {len(names) - len(different)} of {total} {what} byte for byte the uninterrupted run's")
    if different:
        fail(f"{run.name}/: {len(different)} {what} differ from the uninterrupted run's, the first {different[0]}")


def contacts(time_dir, set_name="beads"):
    text = (time_dir / set_name / "contactHistory").read_text()

    def count(key, width):
        entries = text.split(key, 1)[1].split(";", 1)[0].strip()
        entries = re.sub(r"^\d+\s*(?=\()", "", entries)  # a long list starts with its length
        return len(re.findall(r"\d+", entries)) // width
    return count("grainPairs", 2), count("wallContacts", 3)


def series(run, set_name):
    text = (run / "VTK" / f"{set_name}.pvd").read_text()
    return re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)


report = (case / "interruptions").read_text().splitlines()
print("\n".join(report))

# 1. SIGKILL: every step the same.
reference, killed = case / "uninterrupted", case / "killed"
expected, got = times(reference), times(killed)
if got != expected:
    fail(f"killed/ has {len(got)} times, the uninterrupted run {len(expected)}: "
         f"missing {sorted(expected - got, key=float)[:5]}, extra {sorted(got - expected, key=float)[:5]}")
report_same(reference, killed, expected & got, len(expected), "steps")

# 2. What the kills exercised.
kills = [line for line in report if line.startswith("killed ")]
in_write = [line for line in kills if "during the write" in line and "left over nothing" not in line]
if not in_write:
    fail("no SIGKILL left a half-written <time>.tmp: the test did not exercise a kill during a write")
for line in kills:
    if "exit status -9" not in line and "finished first" not in line:
        fail("a SIGKILL did not kill the run: " + line)
    # A killed run's log holds every step up to the kill (block-buffered, it lost the last 4 kB,
    # several steps); one write may fall between its rename and its log line.
    if int(re.search(r"not in the log (\d+)", line).group(1)) > 1:
        fail("a killed run's log lacks times it wrote (the log must be flushed per line): " + line)
starts = [re.search(r"latest time ([^;\s]+)", line).group(1) for line in kills]
history = [contacts(killed / t) for t in starts if (killed / t).is_dir()]
print("contact history at the times the continuations started from (grain pairs, wall contacts):", history)
if not history or max(p for p, _ in history) < 50 or max(w for _, w in history) < 15:
    fail("the continuations started with too little contact history (want >= 50 pairs and >= 15 wall contacts at one start)")
for set_name in ("water", "beads"):
    a, b = series(reference, set_name), series(killed, set_name)
    missing = [f for _, f in b if not (killed / "VTK" / f).is_file()]
    if a != b or missing:
        fail(f"VTK/{set_name}.pvd of killed/ ({len(b)} entries, {len(missing)} files missing) differs from the "
             f"uninterrupted run's ({len(a)} entries)")

# 3. SIGTERM and SIGINT.
reference, signalled = case / "uninterruptedRunTime", case / "signalled"
log = (signalled / "log.isphDem").read_text()
stopped = re.findall(r"Stopped by signal (\d+) after writing time (\S+)", log)
print("signalled/: stopped by", ", ".join(f"signal {s} at {t}" for s, t in stopped) or "nothing")
for line in report:
    if line.startswith("signalled ") and "exit status 0" not in line:
        fail("a signal did not end the run cleanly: " + line)
if [s for s, _ in stopped] != ["15", "2"]:
    fail(f"expected a clean stop by SIGTERM (15), then by SIGINT (2); the log has {stopped}")
expected, got = times(reference), times(signalled)
extra = got - expected
if not expected <= got or extra != {t for _, t in stopped if t not in expected}:
    fail(f"signalled/ should hold the uninterrupted write times plus the signals' times; missing "
         f"{sorted(expected - got, key=float)}, extra {sorted(extra, key=float)}")
report_same(reference, signalled, expected & got, len(expected), "write times")

print("crash safety:", "FAILED" if failures else "passed")
sys.exit(1 if failures else 0)
