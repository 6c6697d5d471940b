"""Absorption of SPH particles back into the VOF grid: Test-absorptionModel.

The C++ unit test runs on a meshed copy of its shipped case, prints what it
measured and exits non-zero on a failure; the tests below assert on the exit
code and on the printed numbers, and check that bad entries of
constant/sphCloudProperties end in a fatal error naming file and entry.
"""

import re
import shutil
from pathlib import Path

import pytest

from conftest import run

UNIT = Path(__file__).resolve().parent / "unit"
APP = "Test-absorptionModel"
COEFFS = "subModels/alphaThresholdCoeffs"


def number(output, label):
    """The number printed after a label at the start of a line."""
    m = re.search(
        r"^" + re.escape(label) + r"\s+([-+0-9.eE]+)", output, re.MULTILINE
    )
    assert m, f"'{label}' not in the output"
    return float(m.group(1))


@pytest.fixture
def case(tmp_path):
    """A meshed copy of the unit test's case."""
    dest = tmp_path / APP
    shutil.copytree(UNIT / APP / "case", dest)
    run(["blockMesh"], dest)
    return dest


def foam_dictionary(case, *args):
    run(["foamDictionary", *args, "constant/sphCloudProperties"], case)


def test_absorption_model(case):
    out = run([APP], case).output
    assert "All checks passed" in out

    # 1. landing: 25 placed in air, none taken there, all taken in liquid
    assert number(out, "particles placed in air") == 25
    assert number(out, "absorbed while in air") == 0
    assert number(out, "marked airborne") == 25
    assert number(out, "absorbed after landing") == 25
    assert number(out, "particles left") == 0
    assert number(out, "sum(dVolume)") == pytest.approx(
        number(out, "volume of the particles"), rel=1e-14
    )
    assert number(out, "|d(alpha V) - v|/(alpha V)") < 1e-14
    assert number(out, "|sum(dalpha V) - v|/v") < 1e-13
    assert number(out, "max |dV - vCell|/V") < 1e-14
    assert number(out, "|sum dM - P|/|P|") < 1e-14

    # 2. fresh particles are kept until minAge
    assert number(out, "absorbed while fresh") == 0
    assert number(out, "absorbed at minAge") == 10

    # 3. returned exactly when liquidTime reaches maxLiquidTime
    assert number(out, "calls to reach maxLiquidTime") == 5
    assert number(out, "returned before") == 0
    assert number(out, "returned at maxLiquidTime") == 20
    assert number(out, "returned after") == 0
    assert number(out, "particles in gas kept") == 5

    # 4. spill: alpha never above 1, the excess shared by room
    assert number(out, "alpha of the cell after") == pytest.approx(
        1, abs=1e-15)
    assert number(out, "max |share - expected|/V") < 1e-15
    assert number(out, "other cells changed") == 0
    for m in re.finditer(r"^max alpha\s+([-+0-9.eE]+)", out, re.MULTILINE):
        assert float(m.group(1)) <= 1

    # 4b. no room: the particle keeps 0.3 V of its 0.5 V
    assert number(out, "kept with the rest") == 1
    assert number(out, "kept / v") == pytest.approx(0.6, rel=1e-13)
    assert number(out, "|d(alpha V) + dv|/(alpha V)") < 1e-14
    assert number(out, "|dM + P_kept - P|/|P|") < 1e-14

    # 5. options
    assert number(out, "no momentum: max |dM|") == 0


def test_defaults(case):
    """Without the coefficients dictionary the documented defaults apply."""
    foam_dictionary(case, "-entry", COEFFS, "-remove")
    out = run([APP], case).output
    assert "All checks passed" in out
    assert "airborneAlpha alphaAbsorb   0.5 0.5" in out
    assert re.search(r"^minAge maxLiquidTime\s+0.02 0.05", out, re.MULTILINE)


def expect_fatal(case, entry):
    res = run([APP], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert f"'{entry}'" in res.output
    assert "sphCloudProperties" in res.output
    return res.output


@pytest.mark.parametrize(
    "entry, value",
    [
        ("airborneAlpha", "0"),
        ("airborneAlpha", "1.5"),
        ("alphaAbsorb", "1"),
        ("alphaAbsorb", "-0.2"),
        ("alphaAbsorb", "0.3"),     # below airborneAlpha 0.5
        ("minAge", "-1"),
        ("maxLiquidTime", "0"),
        ("maxLiquidTime", "-0.05"),
        ("maxLiquidTime", "1e300"),
    ],
)
def test_bad_coefficient(case, entry, value):
    foam_dictionary(case, "-entry", f"{COEFFS}/{entry}", "-set", value)
    expect_fatal(case, entry)


def test_misspelt_coefficient(case):
    foam_dictionary(case, "-entry", f"{COEFFS}/maxLiquidtime", "-add", "0.1")
    out = expect_fatal(case, "maxLiquidtime")
    assert "maxLiquidTime" in out


def test_unknown_model(case):
    foam_dictionary(case, "-entry", "subModels/absorptionModel", "-set",
                    "alphaTreshold")
    res = run([APP], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert "alphaTreshold" in res.output
    assert "sphCloudProperties" in res.output
    # the valid names are listed
    assert "alphaThreshold" in res.output and "none" in res.output


def test_missing_model(case):
    foam_dictionary(case, "-entry", "subModels/absorptionModel", "-remove")
    expect_fatal(case, "absorptionModel")
