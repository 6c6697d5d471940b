"""Helpers shared by the bench scripts that run stock interFoam and
hybridInterFoam side by side (damBreakValidation, splashStudy): one
measured run, the machine and commit, a frozen copy of a build, and the
table of runs merged over invocations."""

import csv
import hashlib
import os
import platform
import shutil
import subprocess
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]


def run_measured(args, cwd, log_name, lib_path, niceness=0):
    """Wall-clock seconds and CPU seconds (user + system) of one command,
    its output in cwd/log_name, run with LD_LIBRARY_PATH lib_path (and
    niceness added to its nice value)."""
    env = dict(os.environ, LD_LIBRARY_PATH=lib_path)
    with open(Path(cwd) / log_name, "w") as log:
        start = time.perf_counter()
        proc = subprocess.Popen(
            [str(a) for a in args], cwd=cwd, stdout=log,
            stderr=subprocess.STDOUT, env=env,
            preexec_fn=(lambda: os.nice(niceness)) if niceness else None)
        _, status, usage = os.wait4(proc.pid, 0)
        seconds = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{args[0]} failed in {cwd} (see {log_name})")
    return seconds, usage.ru_utime + usage.ru_stime


def machine():
    """Number of CPUs, CPU model and the project's short commit."""
    model = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=PROJECT,
            capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    return os.cpu_count(), model, commit


def snapshot(exe, folder):
    """A copy of the executable exe and of the project libraries it links
    (build/lib beside its build/bin) in folder, so that one invocation
    uses one build while build/ is rebuilt; a stock executable (outside
    the project) is used in place.  Returns the executable to run, the
    LD_LIBRARY_PATH to run it with, and the first 12 hex digits of the
    sha256 over the files."""
    exe = Path(exe)
    if not str(exe.resolve()).startswith(str(PROJECT)):
        digest = hashlib.sha256(exe.read_bytes()).hexdigest()[:12]
        return exe, os.environ.get("LD_LIBRARY_PATH", ""), digest
    user_lib = exe.resolve().parent.parent / "lib"
    path = f"{user_lib}:{os.environ.get('LD_LIBRARY_PATH', '')}"
    (folder / "bin").mkdir(parents=True)
    (folder / "lib").mkdir()
    copied = [Path(shutil.copy2(exe, folder / "bin"))]
    ldd = subprocess.run(["ldd", str(exe)], capture_output=True, text=True,
                         check=True, env=dict(os.environ,
                                              LD_LIBRARY_PATH=path)).stdout
    for line in ldd.splitlines():
        parts = line.split("=>")
        if len(parts) == 2 and parts[1].strip().startswith(str(user_lib)):
            lib = Path(parts[1].split()[0])
            copied.append(Path(shutil.copy2(lib, folder / "lib")))
    sha = hashlib.sha256()
    for f in copied:
        sha.update(f.read_bytes())
    path = f"{folder / 'lib'}:{os.environ.get('LD_LIBRARY_PATH', '')}"
    return copied[0], path, sha.hexdigest()[:12]


def merge_runs(path, new_rows, key, fields, solvers):
    """The runs table at path (CSV): its earlier rows, replaced by the new
    ones of the same (solver, key), ordered by key then by the order of
    solvers; written back and returned."""
    path = Path(path)
    rows = {}
    if path.exists():
        with open(path) as f:
            for r in csv.DictReader(f):
                rows[(r["solver"], int(r[key]))] = r
    for r in new_rows:
        rows[(r["solver"], int(r[key]))] = r
    rank = {s: i for i, s in enumerate(solvers)}
    ordered = [rows[k] for k in sorted(
        rows, key=lambda k: (k[1], rank.get(k[0], len(rank))))]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in ordered:
            w.writerow({k: r.get(k, "") for k in fields})
    return ordered
