"""Every dictionary the project reads rejects an entry it does not know.

A misspelt optional entry would otherwise fall back to its default without
a word (``boundalpha false;`` leaving the alpha repair on).  Each case below
misspells one entry of one dictionary; the application must stop with an
OpenFOAM fatal error that names the file, the misspelt entry and the entry
meant ("did you mean"), exit non-zero and write no time directory.
"""

import shutil
from pathlib import Path

import pytest
from foamlib import FoamFile

from conftest import run

CASES_DIR = Path(__file__).resolve().parent / "cases"


def prepare(tmp_path, name):
    case = tmp_path / name
    shutil.copytree(CASES_DIR / name, case)
    shutil.copytree(case / "0.orig", case / "0")
    # Two steps at most, should a misspelt entry be accepted
    control = FoamFile(case / "system" / "controlDict")
    control["endTime"] = 2 * float(control["deltaT"])
    control["maxDeltaT"] = float(control["deltaT"])
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def rename(path, keys, new):
    """Rename the entry keys[-1] (inside the dictionaries keys[:-1])."""
    def breakage(case):
        f = FoamFile(case / path)
        d = f
        for k in keys[:-1]:
            d = d[k]
        value = d[keys[-1]]
        del d[keys[-1]]
        d[new] = value
    return breakage


def add(path, keys, value):
    def breakage(case):
        f = FoamFile(case / path)
        d = f
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return breakage


CLOUD = "constant/sphCloudProperties"
SOLVER = ["hybridInterFoam"]

# name: (case, breakage, application, file named, misspelt, meant)
CASES = {
    "cloud top level": (
        "dropSplash2D", rename(CLOUD, ["active"], "activ"),
        SOLVER, "sphCloudProperties", "activ", "active"),
    "cloud solution": (
        "dropSplash2D", add(CLOUD, ["solution", "boundalpha"], False),
        SOLVER, "sphCloudProperties", "boundalpha", "boundAlpha"),
    "cloud constantProperties": (
        "dropSplash2D", rename(CLOUD, ["constantProperties", "rho0"], "rh0"),
        SOLVER, "sphCloudProperties", "rh0", "rho0"),
    "cloud subModels": (
        "dropSplash2D",
        add(CLOUD, ["subModels", "bodyInteractionMdel"], "none"),
        SOLVER, "sphCloudProperties", "bodyInteractionMdel",
        "bodyInteractionModel"),
    "cloud sphDynamics maxMach": (
        "dropSplash2D", add(CLOUD, ["subModels", "sphDynamics", "maxmach"],
                            0.05),
        SOLVER, "sphCloudProperties", "maxmach", "maxMach"),
    "cloud sphDynamics skin": (
        "dropSplash2D", add(CLOUD, ["subModels", "sphDynamics", "skn"], 0.2),
        SOLVER, "sphCloudProperties", "skn", "skin"),
    "cloud sphDynamics timeStepCoeffs": (
        "dropSplash2D",
        add(CLOUD, ["subModels", "sphDynamics", "timeStepCoefs"],
            {"acoustic": 0.2}),
        SOLVER, "sphCloudProperties", "timeStepCoefs", "timeStepCoeffs"),
    "cloud timeStepCoeffs entry": (
        "dropSplash2D",
        add(CLOUD, ["subModels", "sphDynamics", "timeStepCoeffs"],
            {"acoustc": 0.2}),
        SOLVER, "sphCloudProperties", "acoustc", "acoustic"),
    "cloud seeding coeffs": (
        "dropSplash2D",
        rename(CLOUD, ["subModels", "underResolvedCellCoeffs",
                       "seedFraction"], "seedfraction"),
        SOLVER, "sphCloudProperties", "seedfraction", "seedFraction"),
    "cloud absorption coeffs": (
        "dropSplash2D",
        rename(CLOUD, ["subModels", "alphaThresholdCoeffs", "maxLiquidTime"],
               "maxLiquidTim"),
        SOLVER, "sphCloudProperties", "maxLiquidTim", "maxLiquidTime"),
    "volume ledger": (
        "dropSplash2D",
        rename("system/controlDict", ["volumeLedger", "writePrecision"],
               "writePrecison"),
        SOLVER, "controlDict", "writePrecison", "writePrecision"),
    "rigid body fvOption": (
        "rigidBody2D",
        rename("system/fvOptions",
               ["body", "rigidBodyPenalisationCoeffs", "virtualMassCoeff"],
               "virtualMassCoef"),
        SOLVER, "fvOptions", "virtualMassCoef", "virtualMassCoeff"),
    "rigid body properties": (
        "rigidBody2D",
        add("constant/rigidBodyProperties", ["orientaton"],
            [1, 0, 0, 0, 1, 0, 0, 0, 1]),
        SOLVER, "rigidBodyProperties", "orientaton", "orientation"),
    "rigid body shape": (
        "rigidBody2D",
        add("constant/rigidBodyProperties", ["shape", "radus"], 0.1),
        SOLVER, "rigidBodyProperties", "radus", "radius"),
    "hybridSurfaceDict": (
        "dropSplash2D",
        add("system/hybridSurfaceDict", ["refinment"], 3),
        ["hybridSurface", "-time", "0"], "hybridSurfaceDict", "refinment",
        "refinement"),
}


def digest(case):
    """Names and sizes of everything under the time and output folders."""
    return sorted(
        (str(p.relative_to(case)), p.stat().st_size)
        for p in case.rglob("*")
        if p.is_file() and not p.name.startswith("log.")
        and p.relative_to(case).parts[0] not in ("constant", "system")
    )


@pytest.mark.parametrize("name", sorted(CASES))
def test_unknown_entry_is_fatal(tmp_path, name):
    case_name, breakage, app, filename, wrong, meant = CASES[name]
    case = prepare(tmp_path, case_name)
    hsd = case / "system" / "hybridSurfaceDict"
    if name == "hybridSurfaceDict" and not hsd.exists():
        hsd.write_text(
            "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            "    class dictionary;\n    object hybridSurfaceDict;\n}\n"
            "refinement 2;\n"
        )
    breakage(case)
    before = digest(case)

    result = run(app, case, check=False, timeout=300)

    assert result.returncode != 0, (
        f"{name}: '{wrong}' accepted\n" + result.tail())
    out = result.output
    assert "FOAM FATAL" in out, result.tail()
    assert filename in out, result.tail()
    assert f"Unknown entry '{wrong}'" in out, result.tail()
    assert f"Did you mean '{meant}'?" in out, result.tail()
    assert digest(case) == before, f"{name}: output changed"


def test_closest_entry_is_not_forced(tmp_path):
    """A keyword unlike any valid one gets no guess, only the list."""
    case = prepare(tmp_path, "dropSplash2D")
    add(CLOUD, ["solution", "frobnicate"], 1)(case)
    result = run(SOLVER, case, check=False, timeout=300)
    assert result.returncode != 0, result.tail()
    assert "Unknown entry 'frobnicate'" in result.output, result.tail()
    assert "Did you mean" not in result.output, result.tail()
    assert "boundAlphaTolerance" in result.output, result.tail()


def test_kept_coefficients_of_other_models_are_valid(tmp_path):
    """A case may keep the Coeffs of models it does not select now."""
    case = prepare(tmp_path, "dropSplash2D")
    add(CLOUD, ["subModels", "thinLiquidCoeffs"], {"layers": 1})(case)
    add(CLOUD, ["subModels", "resolvedLiquidCoeffs"], {"layers": 3})(case)
    result = run(SOLVER, case, check=False, timeout=300)
    assert result.returncode == 0, result.tail()
