"""Interrupted runs: a solver killed with SIGKILL at chosen points,
restarted from the latest complete time directory until it finishes, and
what is compared with an uninterrupted run.  Used by tests/test_restart.py
and bench/restart.

A kill point is either a file of a write time, ("open", "<time>/<file>"):
the solver is killed the moment it opens that file (strace's syscall fault
injection), so the time directory is left half written; or a step count,
("step", n): killed after its n-th "Time = " line of output, between
writes.  Both are exact points of the computation, so a seeded choice of
them is reproducible whatever the machine's load."""

import os
import random
import re
import shutil
import signal
import subprocess
from pathlib import Path

import numpy as np
from foamlib import FoamCase, FoamFieldFile

MARKER = ".writing"
REFUSED = "was not completely written"


def time_dirs(case):
    """The time directories of a case, sorted by time, names as written."""
    found = []
    for d in Path(case).iterdir():
        try:
            found.append((float(d.name), d.name))
        except ValueError:
            continue
    return [name for _, name in sorted(found)]


def run(case, solver="hybridInterFoam", kill=None, env=None, log=None):
    """Run solver (a name, or a command line as a list) in case (its
    controlDict says where to start); kill it at the kill point if one is
    given.  The exit code and the log text."""
    args = [solver] if isinstance(solver, str) else list(solver)
    if kill is not None and kill[0] == "open":
        target = Path(case).resolve() / kill[1]
        args = ["strace", "-f", "-qq", "-o", os.devnull, "-P", str(target),
                "-e", "trace=openat",
                "-e", "inject=openat:signal=KILL:when=1"] + args
    proc = subprocess.Popen(args, cwd=case, env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    lines, steps = [], 0
    for line in proc.stdout:
        lines.append(line)
        if kill is not None and kill[0] == "step" \
                and line.startswith("Time = "):
            steps += 1
            if steps == kill[1]:
                os.kill(proc.pid, signal.SIGKILL)
                break
    proc.stdout.close()
    code = proc.wait()
    text = "".join(lines)
    if log is not None:
        with open(log, "a") as f:
            f.write(text)
    return code, text


def plan(reference, seed, kills=3, gap=3, steps=(3, 8)):
    """Seeded kill points against the uninterrupted reference run: kills
    alternate between opening a file of a write time (a half-written
    directory; write times at least gap writes apart, any file the
    reference wrote there) and a step count of the restarted run (between
    writes, from steps[0] to steps[1]), so that each comes after the
    restart from the one before."""
    rng = random.Random(seed)
    times = time_dirs(reference)[1:-1]       # not 0, not the end
    opens = (kills + 1) // 2
    room = len(times) - 1 - (opens - 1) * gap
    if room < 1:
        raise ValueError(f"{reference}: too few write times for {kills}"
                         " kills")
    first = sorted(rng.sample(range(room), opens))
    chosen = [i + k * gap for k, i in enumerate(first)]
    points = []
    for k in range(kills):
        if k % 2 == 0:
            t = times[chosen[k // 2]]
            files = sorted(
                str(p.relative_to(Path(reference) / t))
                for p in (Path(reference) / t).rglob("*") if p.is_file())
            points.append(("open", f"{t}/{rng.choice(files)}"))
        else:
            points.append(("step", rng.randint(*steps)))
    return points


def interrupted_run(case, points, solver="hybridInterFoam", env=None,
                    log=None):
    """Run case with startFrom latestTime through the kill points and to
    the end.  What happened at every start: a list of dicts (start time,
    exit code, refused: the solver refused a half-written directory)."""
    control = FoamCase(case).control_dict
    control["startFrom"] = "latestTime"
    history = []
    for point in list(points) + [None]:
        while True:
            start = time_dirs(case)[-1]
            code, text = run(case, solver, point, env, log)
            refused = REFUSED in text
            history.append({"start": start, "kill": point, "exit": code,
                            "refused": refused, "log": text})
            if refused:
                # What a user does on the message: remove it, start again
                shutil.rmtree(Path(case) / start)
                continue
            break
        if point is None and code != 0:
            raise RuntimeError(f"{case}: the last run failed ({code})")
        if point is not None and code == 0:
            raise RuntimeError(f"{case}: the run ended before {point}")
    return history


def field(case, time, name):
    return np.asarray(
        FoamFieldFile(Path(case) / time / name).internal_field, dtype=float)


def compare_time(a, b, time):
    """Largest absolute differences between two cases' fields at a time,
    and whether every file of that time directory is byte-identical."""
    da, db = Path(a) / time, Path(b) / time
    files_a = sorted(p.relative_to(da) for p in da.rglob("*") if p.is_file())
    files_b = sorted(p.relative_to(db) for p in db.rglob("*") if p.is_file())
    diff = {"files": files_a == files_b}
    diff["identical"] = diff["files"] and all(
        (da / f).read_bytes() == (db / f).read_bytes() for f in files_a)
    for name in ("alpha.water", "U", "p_rgh"):
        diff[name] = float(np.abs(field(a, time, name)
                                  - field(b, time, name)).max())
    return diff


def ledger_rows(case):
    """All rows of every volumeLedger.dat of a case, by time, and the
    'initial' volume each file states."""
    rows, initials = [], []
    for dat in sorted((Path(case) / "postProcessing" / "volumeLedger")
                      .glob("*/volumeLedger*.dat")):
        for line in dat.read_text().splitlines():
            m = re.match(r"#\s*initial\s*:?\s*(\S+)", line)
            if m:
                initials.append(float(m.group(1)))
            elif line.strip() and not line.startswith("#"):
                rows.append([float(x) for x in line.split()])
    return np.array(rows), initials
