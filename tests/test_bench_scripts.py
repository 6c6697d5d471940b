"""The bench scripts still build their cases: the studies run for hours,
and a broken import or a renamed case-builder attribute only shows at run
time (study3d.py once failed this way after the case builders moved to
python/hybridcases).  Each script's --help (slow: 15 interpreters), and
the 3D splash study's case builder on a tiny grid for every competitor."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import bench_study3d

PROJECT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted(p for p in (PROJECT / "bench").rglob("*.py")
                 if p.name != "benchlib.py"
                 and "argparse" in p.read_text())
NEEDS = {"diagnose.py": "scipy"}


@pytest.mark.slow
@pytest.mark.parametrize("script", SCRIPTS,
                         ids=[str(p.relative_to(PROJECT)) for p in SCRIPTS])
def test_help(script):
    needed = NEEDS.get(script.name)
    if needed and importlib.util.find_spec(needed) is None:
        pytest.skip(f"{needed} (bench/requirements.txt) not installed")
    done = subprocess.run([sys.executable, str(script), "--help"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "usage" in done.stdout


@pytest.mark.parametrize("solver", ["interFoam", "hybridInterFoam",
                                    "interIsoFoam", "interFoamAMR"])
def test_study3d_builds_its_cases(tmp_path, solver):
    study = bench_study3d()
    cloud = PROJECT / "etc" / "caseDicts" / "sphCloudProperties"
    case = study.make_case(tmp_path, 8, solver, 0.01, 0.005,
                           cloud if solver == "hybridInterFoam" else None)
    assert (case / "constant" / "polyMesh" / "owner").exists()
    alpha = (case / "0" / "alpha.water").read_bytes()
    assert b"nonuniform" in alpha
    has_cloud = (case / "constant" / "sphCloudProperties").exists()
    assert has_cloud == (solver == "hybridInterFoam")
