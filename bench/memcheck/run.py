"""Memory errors under valgrind (issue 14, item 1).

Runs, each under valgrind's memcheck (invalid reads and writes, use of
uninitialised values, bad frees; leaks are not counted: OpenFOAM keeps
its run-time tables to the end), in temporary copies:

unit    the C++ unit tests of tests/unit (on their shipped cases, meshed
        here; Test-liquidSurface on a 16^3 cube, Test-alphaBounding on
        tests/cases/dropSplash2D); Test-sphPoiseuille is left out (a
        long run: minutes of CPU natively)
2D      tests/cases/dropSplash2D run natively to 0.03 s (the splash: a
        few tens of particles in the air), then 10 steps of
        hybridInterFoam and hybridSurface
3D      the polyDualMesh box of tests/test_surface_meshes.py (particles
        in polyhedra, the case of issue 14), hybridSurface; and a 3D drop
        splash on a 10^3 box, the same way as 2D
body    tests/cases/rigidBody2D (a body, no cloud), 10 steps
parallel dropSplash2D at 0.03 s decomposed in two: 10 steps of
        hybridInterFoam -parallel and hybridSurface -parallel, each rank
        under valgrind

Prints one line per run (valgrind's error count, the exit code, wall
seconds, the most particles the run had) and exits 1 if any run has an
error or fails.  Output (the logs
of every run) in a temporary folder, kept with --keep.

    bench/memcheck/run.sh [--only unit 2D 3D body parallel] [--keep]
"""

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
PROJECT = HERE.parents[1]
sys.path.insert(0, str(PROJECT / "python"))

from hybridcases.surface import make_cube, make_dual_box  # noqa: E402

UNIT = PROJECT / "tests" / "unit"
CASES = PROJECT / "tests" / "cases"
VALGRIND = [
    "valgrind", "--tool=memcheck", "--error-exitcode=99",
    "--leak-check=no", "--track-origins=yes", "--num-callers=30",
    f"--suppressions={HERE / 'openfoam.supp'}",
]
ERROR = (r"==\d+== (Invalid \w+ of size \d+|Conditional jump[^\n]*|"
         r"Use of uninitialised[^\n]*|Invalid free[^\n]*|"
         r"Mismatched free[^\n]*|Syscall param[^\n]*)")
HEADER = ("FoamFile {{ version 2.0; format ascii; class dictionary; "
          "object {}; }}\n")
STEPS = 10
# The drop splashes start from here, run natively: particles in the air
SPLASH = 0.03


def plain(args, cwd):
    """Run a preparing application (not under valgrind)."""
    proc = subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True,
                          stdin=subprocess.DEVNULL)
    if proc.returncode:
        sys.exit(f"{' '.join(args)} failed in {cwd}:\n{proc.stdout[-2000:]}")


class Runs:
    """The valgrind runs and their results."""

    def __init__(self):
        self.rows = []

    def check(self, name, args, cwd, np=1):
        """Run args under valgrind (each of np ranks), record the errors."""
        cwd = Path(cwd)
        log = cwd / f"log.valgrind.{Path(args[0]).name}"
        vg = VALGRIND + [f"--log-file={log}.%p"]
        if np > 1:
            cmd = ["mpirun", "-np", str(np), "--oversubscribe", *vg, *args,
                   "-parallel"]
        else:
            cmd = [*vg, *args]
        start = time.time()
        proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True,
                              stdin=subprocess.DEVNULL)
        wall = time.time() - start
        (cwd / f"log.{Path(args[0]).name}").write_text(proc.stdout)
        errors = 0
        kinds = set()
        for f in cwd.glob(log.name + ".*"):
            # (a log without a summary: a child that forked and ran
            # another program, which valgrind does not follow)
            text = f.read_text()
            found = re.findall(ERROR, text)
            match = re.search(r"ERROR SUMMARY: (\d+) errors", text)
            errors += int(match.group(1)) if match else len(found)
            kinds.update(found)
        row = (name, errors, proc.returncode, wall, sorted(kinds), cwd)
        self.rows.append(row)
        status = "ok" if errors == 0 and proc.returncode == 0 else "FAILED"
        counts = re.findall(r"^Cloud \w+: particles = (\d+)", proc.stdout,
                            flags=re.M)
        counts += re.findall(r"^ +particles +: (\d+)", proc.stdout,
                             flags=re.M)
        cloud = f"  particles {max(int(n) for n in counts)}" if counts else ""
        print(f"{name:46s} errors {errors:4d}  exit {proc.returncode:3d}  "
              f"{wall:7.1f} s  {status}{cloud}", flush=True)
        for kind in sorted(kinds):
            print(f"{'':46s} {kind}")

    def failed(self):
        return [r for r in self.rows if r[1] or r[2]]


def control(case, **entries):
    """Set controlDict entries (added if missing)."""
    path = Path(case) / "system" / "controlDict"
    text = path.read_text()
    for key, value in entries.items():
        text, n = re.subn(rf"^{key}\s+[^;]+;", f"{key} {value};", text,
                          flags=re.M)
        if not n:
            text += f"\n{key} {value};\n"
    path.write_text(text)


def warm(case, start):
    """Run a case natively to time start (written there), so that the
    valgrind run begins with particles in the air."""
    control(case, endTime=start, writeInterval=start,
            writeControl="adjustable")
    plain(["hybridInterFoam"], case)


def short(case, start=0, steps=STEPS):
    """Cut a case's run to a few time steps of its deltaT, from start (the
    latest time)."""
    text = (Path(case) / "system" / "controlDict").read_text()
    dt = float(re.search(r"^deltaT\s+([^;]+);", text, re.M).group(1))
    control(case, startFrom="latestTime", endTime=start + steps * dt,
            writeInterval=steps * dt, writeControl="runTime",
            adjustTimeStep="no")


def copy_case(name, dest):
    case = Path(dest) / name
    shutil.copytree(CASES / name, case)
    if (case / "0.orig").is_dir():
        shutil.copytree(case / "0.orig", case / "0")
    return case


def unit(runs, root):
    for exe in sorted(UNIT.glob("Test-*")):
        name = exe.name
        if name == "Test-sphPoiseuille":
            continue
        case = root / name
        if (exe / "case").is_dir():
            shutil.copytree(exe / "case", case)
            plain(["blockMesh"], case)
            args = [name]
        elif name == "Test-liquidSurface":
            case = make_cube(case, 16)
            args = [name, "-mode", "half", "-radius", "0.25"]
        elif name == "Test-alphaBounding":
            shutil.copytree(CASES / "dropSplash2D", case,
                            ignore=shutil.ignore_patterns("0.orig"))
            plain(["blockMesh"], case)
            args = [name]
        else:
            case.mkdir()
            args = [name]
        if name == "Test-plicReconstruction":
            args += ["-nNormals", "20"]
        runs.check(f"unit {name}", args, case)


def two_d(runs, root):
    case = copy_case("dropSplash2D", root / "2D")
    plain(["blockMesh"], case)
    plain(["setFields"], case)
    warm(case, SPLASH)
    short(case, SPLASH)
    runs.check("2D dropSplash2D hybridInterFoam", ["hybridInterFoam"], case)
    runs.check("2D dropSplash2D hybridSurface",
               ["hybridSurface", "-latestTime"], case)


def three_d(runs, root):
    case = make_dual_box(root / "3D-polyDual")[0]
    runs.check("3D polyDualMesh box hybridSurface", ["hybridSurface"], case)

    # The drop splash in 3D: a 10^3 box, the drop a sphere
    case = copy_case("dropSplash2D", root / "3D-splash")
    mesh = case / "system" / "blockMeshDict"
    text = mesh.read_text().replace(" 0.025)", " 1)")
    text = text.replace("(40 40 1)", "(10 10 10)")
    text = text.replace("frontAndBack", "frontBackWall")
    text = re.sub(r"(frontBackWall\s*\{\s*type\s+)empty;", r"\1wall;", text)
    mesh.write_text(text)
    for field in (case / "0").iterdir():
        field.write_text(re.sub(r"\n\s*frontAndBack\s*\{[^}]*\}", "",
                                field.read_text()))
    (case / "system" / "setFieldsDict").write_text(
        HEADER.format("setFieldsDict")
        + "defaultFieldValues (volScalarFieldValue alpha.water 0 "
        "volVectorFieldValue U (0 0 0));\n"
        "regions (boxToCell { box (-1 -1 -1) (1 0.06 1); fieldValues "
        "(volScalarFieldValue alpha.water 1); }\n"
        "sphereToCell { centre (0.1 0.11 0.1); radius 0.04; fieldValues "
        "(volScalarFieldValue alpha.water 1 "
        "volVectorFieldValue U (0 -5 0)); });\n")
    plain(["blockMesh"], case)
    plain(["setFields"], case)
    warm(case, SPLASH)
    short(case, SPLASH)
    runs.check("3D drop splash hybridInterFoam", ["hybridInterFoam"], case)
    runs.check("3D drop splash hybridSurface",
               ["hybridSurface", "-latestTime"], case)


def body(runs, root):
    case = copy_case("rigidBody2D", root / "body")
    plain(["blockMesh"], case)
    if (case / "system" / "setFieldsDict").is_file():
        plain(["setFields"], case)
    short(case)
    runs.check("body rigidBody2D hybridInterFoam", ["hybridInterFoam"], case)


def parallel(runs, root):
    case = copy_case("dropSplash2D", root / "parallel")
    plain(["blockMesh"], case)
    plain(["setFields"], case)
    warm(case, SPLASH)
    short(case, SPLASH)
    plain(["decomposePar", "-latestTime"], case)
    runs.check("parallel dropSplash2D hybridInterFoam (np 2)",
               ["hybridInterFoam"], case, np=2)
    runs.check("parallel dropSplash2D hybridSurface (np 2)",
               ["hybridSurface", "-latestTime"], case, np=2)


KINDS = {"unit": unit, "2D": two_d, "3D": three_d, "body": body,
         "parallel": parallel}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--only", nargs="+", choices=list(KINDS),
                        default=list(KINDS))
    parser.add_argument("--keep", action="store_true",
                        help="keep the cases and logs (their folder printed)")
    args = parser.parse_args()
    if shutil.which("valgrind") is None:
        sys.exit("valgrind is not installed")

    root = Path(tempfile.mkdtemp(prefix="memcheck-"))
    runs = Runs()
    try:
        for kind in args.only:
            KINDS[kind](runs, root)
    finally:
        if args.keep:
            print(f"cases and logs in {root}")
        else:
            shutil.rmtree(root, ignore_errors=True)
    failed = runs.failed()
    print(f"{len(runs.rows)} runs, {len(failed)} with errors or failing")
    for name, errors, code, _, kinds, cwd in failed:
        print(f"  {name}: {errors} errors, exit {code} ({cwd})")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
