"""sphCloud particles, cloud and PLIC seeding: the C++ unit tests.

Each Test-* executable runs on a copy of its shipped case (meshed here with
blockMesh), prints what it measured and exits non-zero on a failure.  The
tests below assert on the exit code and on the printed numbers.
"""

import re
import shutil
from pathlib import Path

import pytest

from conftest import run

UNIT = Path(__file__).resolve().parent / "unit"


def number(output, label):
    """The number printed after a label at the start of a line."""
    m = re.search(
        r"^" + re.escape(label) + r"\s+([-+0-9.eE]+)", output, re.MULTILINE
    )
    assert m, f"'{label}' not in the output"
    return float(m.group(1))


def unit_case(name, tmp_path):
    """A meshed copy of tests/unit/<name>/case."""
    case = tmp_path / name
    shutil.copytree(UNIT / name / "case", case)
    run(["blockMesh"], case)
    return case


def test_plic_reconstruction(tmp_path):
    case = unit_case("Test-plicReconstruction", tmp_path)
    out = run(["Test-plicReconstruction", "-nNormals", "200"], case).output
    assert "All checks passed" in out
    assert number(out, "planes placed") == 32*200
    assert number(out, "max |sum(tets) - V|/V") <= 1e-12
    assert number(out, "max |Vliq - alpha V|/(alpha V)") <= 1e-12
    assert number(out, "monotonicity violations") == 0
    assert number(out, "points outside their cell") == 0
    assert number(out, "points above the plane") == 0
    assert number(out, "max |mean - centroid|/stderr") < 5
    assert number(out, "points differing, reversed order") == 0
    assert number(out, "points equal, other time index") == 0


def check_parcel_io(out, vtk=True):
    assert "All checks passed" in out
    n = number(out, "written particles")
    assert n == 216
    assert number(out, "read particles") == n
    assert number(out, "fields differing") == 0
    assert number(out, "max position error") < 1e-12
    assert number(out, "left through open patch") == number(
        out, "expected to leave"
    ) == n / 2
    assert number(out, "outflow after restart") == n / 2
    assert number(out, "remaining") == n / 2
    assert number(out, "volume conservation error") < 1e-12
    assert number(out, "wrong reflected velocity") == 0
    assert number(out, "wrong fields after moves") == 0
    assert number(out, "outside their cell") == 0
    if vtk:
        assert number(out, "fields in the VTK file") == 7


@pytest.mark.parametrize("fmt", ["ascii", "binary"])
def test_sph_parcel_io(tmp_path, fmt):
    case = unit_case("Test-sphParcelIO", tmp_path)
    run(["foamDictionary", "-entry", "writeFormat", "-set", fmt,
         "system/controlDict"], case)
    out = run(["Test-sphParcelIO"], case).output
    check_parcel_io(out)
    cloud = case / "1" / "lagrangian" / "sphCloud"
    for name in ("positions", "U", "volume", "rho", "age", "originId"):
        assert (cloud / name).is_file()
    assert list((case / "VTK" / "lagrangian" / "sphCloud").glob("*.vtp"))


def test_sph_parcel_io_parallel(tmp_path):
    """Two processors split in z: particles cross the processor patch."""
    if shutil.which("mpirun") is None:
        pytest.skip("no mpirun")
    case = unit_case("Test-sphParcelIO", tmp_path)
    run(["decomposePar"], case)
    out = run(["mpirun", "-np", "2", "Test-sphParcelIO", "-parallel"],
              case).output
    check_parcel_io(out, vtk=False)
    for proc in ("processor0", "processor1"):
        assert (case / proc / "1" / "lagrangian" / "sphCloud" /
                "volume").is_file()


def test_seeding_model(tmp_path):
    case = unit_case("Test-seedingModel", tmp_path)
    out = run(["Test-seedingModel"], case).output
    assert "All checks passed" in out
    # 3 surface layers x 10 rows x the 5 columns with x > 0.5
    assert number(out, "cells meeting eq. 1") == 150
    assert number(out, "cells seeded") == 150
    assert number(out, "cells wrongly (not) seeded") == 0
    assert number(out, "cells overdrawn (> alpha V)") == 0
    assert number(out, "max |Vparticles - dV|/V") < 1e-14
    taken = number(out, "volume taken")
    assert abs(number(out, "volume of particles") - taken) <= 1e-12 * taken
    assert number(out, "particles differing, 2nd call") == 0


@pytest.mark.parametrize("gamma", ["1.5", "0", "-0.2"])
def test_seeding_bad_gamma(tmp_path, gamma):
    case = unit_case("Test-seedingModel", tmp_path)
    run(["foamDictionary", "-entry",
         "subModels/underResolvedCellCoeffs/gamma", "-set", gamma,
         "constant/sphCloudProperties"], case)
    res = run(["Test-seedingModel"], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert "'gamma'" in res.output
    assert "sphCloudProperties" in res.output


def test_seeding_unknown_model(tmp_path):
    case = unit_case("Test-seedingModel", tmp_path)
    run(["foamDictionary", "-entry", "subModels/seedingModel", "-set",
         "underResolved", "constant/sphCloudProperties"], case)
    res = run(["Test-seedingModel"], case, check=False)
    assert res.returncode != 0
    assert "underResolvedCell" in res.output and "none" in res.output
