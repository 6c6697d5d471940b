"""Bad input in constant/sphCloudProperties: hybridInterFoam stops at
start-up with a fatal error naming the file and the entry, exits non-zero,
and writes nothing.  Also: settings that can never seed are warned about,
and 'active false' runs as interFoam does."""

import shutil
from pathlib import Path

import pytest
from foamlib import FoamFile

from conftest import run

CASE = Path(__file__).resolve().parent / "cases" / "dropSplash2D"


@pytest.fixture
def splash(tmp_path):
    case = tmp_path / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def props(case):
    return FoamFile(case / "constant" / "sphCloudProperties")


def set_entry(*keys, value):
    def breakage(case):
        d = props(case)
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return breakage


def remove_entry(*keys):
    def breakage(case):
        d = props(case)
        for k in keys[:-1]:
            d = d[k]
        del d[keys[-1]]
    return breakage


CASES = {
    "gamma above 1": (
        set_entry("subModels", "underResolvedCellCoeffs", "gamma",
                  value=1.5),
        ["gamma"],
    ),
    "gamma zero": (
        set_entry("subModels", "underResolvedCellCoeffs", "gamma",
                  value=0),
        ["gamma"],
    ),
    "negative particle volume": (
        set_entry("subModels", "underResolvedCellCoeffs", "particleSpacing",
                  value=-0.5),
        ["particleSpacing"],
    ),
    "negative smoothing length": (
        set_entry("subModels", "sphDynamics", "h", value=-0.003),
        ["h"],
    ),
    "unknown kernel": (
        set_entry("subModels", "sphDynamics", "kernel", value="quintic"),
        ["quintic", "cubicSpline", "wendlandC2"],
    ),
    "unknown seeding model": (
        set_entry("subModels", "seedingModel", value="everywhere"),
        ["everywhere", "underResolvedCell"],
    ),
    "unknown absorption model": (
        set_entry("subModels", "absorptionModel", value="sponge"),
        ["sponge", "alphaThreshold"],
    ),
    "negative alpha bounding tolerance": (
        set_entry("solution", "boundAlphaTolerance", value=-1e-9),
        ["boundAlphaTolerance"],
    ),
    "missing rho0": (
        remove_entry("constantProperties", "rho0"), ["rho0"]
    ),
    "missing sphDynamics": (
        remove_entry("subModels", "sphDynamics"), ["sphDynamics"]
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_cloud_input(splash, name):
    breakage, words = CASES[name]
    breakage(splash)
    result = run(["hybridInterFoam"], splash, check=False)
    assert result.returncode != 0
    assert "FOAM FATAL" in result.output
    assert "sphCloudProperties" in result.output
    for word in words:
        assert word in result.output, (word, result.tail())
    assert sorted(p.name for p in splash.iterdir() if p.name[0].isdigit()
                  and p.suffix != ".orig") \
        == ["0"]


def test_warns_when_seeding_is_impossible(splash):
    set_entry("subModels", "underResolvedCellCoeffs", "gamma",
              value=0.6)(splash)
    from foamlib import FoamCase
    FoamCase(splash).control_dict["endTime"] = 0.001
    out = run(["hybridInterFoam"], splash).output
    assert "gamma" in out and "maxCo" in out and "Warning" in out


def test_inactive_cloud_is_interFoam(splash, tmp_path):
    from foamlib import FoamCase
    import numpy as np
    props(splash)["active"] = False
    FoamCase(splash).control_dict["endTime"] = 0.02
    FoamCase(splash).control_dict["writePrecision"] = 17
    stock = tmp_path / "stock"
    shutil.copytree(splash, stock)
    out = run(["hybridInterFoam"], splash).output
    assert "Cloud sphCloud: inactive" in out
    assert "Cloud sphCloud: particles" not in out
    run(["interFoam"], stock)
    a, b = FoamCase(splash)[-1], FoamCase(stock)[-1]
    assert a.time == b.time
    x = np.asarray(a["alpha.water"].internal_field)
    y = np.asarray(b["alpha.water"].internal_field)
    assert np.abs(x - y).max() <= 1e-12
    assert not (splash / str(a.name) / "lagrangian").exists()
