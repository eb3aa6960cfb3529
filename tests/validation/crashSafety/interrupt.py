"""Interrupts isphDem the ways a machine or a user does, continuing each time from latestTime:

  killed/      SIGKILL three times while a time directory is being written (the kill follows the
               appearance of <time>.tmp) and twice at a random step, then a run to the end;
  signalled/   SIGTERM, then SIGINT, each at a random step (the run must write that time and exit
               with status 0), then a run to the end.

Writes what happened to <case>/interruptions (one line per interruption) for check.py.
Usage: interrupt.py <case dir>"""
import os
import random
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

case = Path(sys.argv[1]).resolve()
random.seed(int(os.environ.get("SPHDEM_CRASH_SEED", "9")))  # the seed is logged; a failing draw can be replayed


def times(run):
    return sorted((p.name for p in run.iterdir() if p.is_dir() and re.fullmatch(r"[0-9.e+-]+", p.name)), key=float)


def start(run):
    log = open(run / "log.isphDem", "a")
    return subprocess.Popen(["isphDem"], cwd=run, stdout=log, stderr=subprocess.STDOUT), log


def steps_done(run):
    """The steps taken over all runs so far. killed/ writes every step: its time directories count
    them, so that a kill does not wait for the log (which must hold every step up to it on its
    own); signalled/ writes every 0.01 s: its log counts them."""
    if run.name == "killed":
        return len(times(run)) - 1
    return (run / "log.isphDem").read_text().count("\nTime = ")


def wait_for_steps(run, process, count):
    """Waits until `count` steps are done (over all runs so far); False if the run ended first."""
    while steps_done(run) < count:
        if process.poll() is not None:
            return False
        time.sleep(0.002)
    return True


def interrupt(run, how, report):
    before = set(times(run))
    stale = {p.name for p in run.glob("*.tmp")}
    logged_before = (run / "log.isphDem").stat().st_size if (run / "log.isphDem").exists() else 0
    process, log = start(run)
    # The first interruption after 30-50 steps (the bed is in contact by then), the others 10-35
    # steps apart: all of them before the end (195 steps).
    done = steps_done(run)
    target = done + (random.randint(30, 50) if done == 0 else random.randint(10, 35))
    hit = "finished first"
    if wait_for_steps(run, process, target):
        if how == "SIGKILL in a write":
            # Poll for a time directory being assembled (a new <time>.tmp) and kill at once.
            deadline = time.time() + 30
            while process.poll() is None and time.time() < deadline:
                fresh = [p.name for p in run.glob("*.tmp") if p.name not in stale]
                if fresh:
                    process.send_signal(signal.SIGKILL)
                    hit = "during the write of " + fresh[0][:-4]
                    break
                time.sleep(0.0002)  # a write takes about 15 ms; the poll must not take a core from the run
        else:
            process.send_signal({"SIGKILL": signal.SIGKILL, "SIGTERM": signal.SIGTERM, "SIGINT": signal.SIGINT}[how])
            hit = f"at step {target}"
    status = process.wait()
    log.close()
    left = sorted(p.name for p in run.glob("*.tmp"))
    written = sorted(set(times(run)) - before, key=float)
    # The log is flushed per line, so it names every time this run wrote; only a kill between a
    # time's rename into place and its "Writing time" line may leave one unnamed.
    with open(run / "log.isphDem", errors="replace") as f:
        f.seek(logged_before)
        said = f.read()
    unlogged = [t for t in written if f"Writing time {t}\n" not in said]
    report.write(f"{run.name} {how}: {hit}; exit status {status}; latest time {times(run)[-1] if times(run) else '-'}; "
                 f"new times {len(written)}; not in the log {len(unlogged)}; left over {' '.join(left) or 'nothing'}\n")
    report.flush()


with open(case / "interruptions", "w") as report:
    report.write(f"seed {os.environ.get('SPHDEM_CRASH_SEED', '9')}\n")
    for how in ["SIGKILL in a write", "SIGKILL", "SIGKILL in a write", "SIGKILL", "SIGKILL in a write"]:
        interrupt(case / "killed", how, report)
    for how in ["SIGTERM", "SIGINT"]:
        interrupt(case / "signalled", how, report)
for run in ("killed", "signalled"):
    process, log = start(case / run)
    status = process.wait()
    log.close()
    if status != 0:
        sys.exit(f"{run}: the run continued to the end failed with status {status} (see {run}/log.isphDem)")
