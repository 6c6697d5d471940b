"""Bad input to hybridInterFoam: each case restarts a damBreak run that has
already written time 0.05, with one thing wrong.  The solver must stop with
an OpenFOAM-style fatal error that names the file and the entry, exit
non-zero, and leave the time directories already written untouched."""


import pytest
from foamlib import FoamCase, FoamFile

from conftest import digest, run





@pytest.fixture
def written(damBreak):
    """The damBreak case run to 0.05, set to restart from there."""
    control = FoamCase(damBreak).control_dict
    control["endTime"] = 0.05
    run(["hybridInterFoam"], damBreak, log="log.first")
    control["endTime"] = 0.1
    control["startFrom"] = "latestTime"
    return damBreak


def rename_entry(file, keywords, new_name):
    """Misspell the last keyword of an entry, keeping its value."""
    parent = FoamFile(file)
    *path, key = keywords
    sub = parent
    for k in path:
        sub = sub[k]
    value = sub[key]
    del sub[key]
    sub[new_name] = value


def misspell_alpha_entry(case):
    rename_entry(
        case / "system" / "fvSolution",
        ("solvers", '"alpha.water.*"', "nAlphaCorr"),
        "nAlphaCor",
    )


def remove_field(case):
    (case / "0.05" / "p_rgh").unlink()


def unknown_turbulence_model(case):
    FoamCase(case).turbulence_properties["simulationType"] = "lamniar"


def unknown_transport_model(case):
    FoamCase(case).transport_properties["water"]["transportModel"] = \
        "Newtonain"


def remove_dictionary(case):
    (case / "constant" / "transportProperties").unlink()


def ledger_precision_out_of_range(case):
    FoamCase(case).control_dict["volumeLedger"]["writePrecision"] = 0


def unknown_scheme(case):
    FoamCase(case).fv_schemes["divSchemes"]["div(phi,alpha)"] = (
        "Gauss", "vanLear"
    )


CASES = {
    # breakage: (what is broken, words the error must name)
    "misspelt entry": (misspell_alpha_entry, ["nAlphaCorr", "fvSolution"]),
    "missing field": (remove_field, ["p_rgh", "0.05"]),
    "unknown turbulence model": (
        unknown_turbulence_model, ["lamniar", "laminar"]
    ),
    "unknown transport model": (
        unknown_transport_model, ["Newtonain", "Newtonian"]
    ),
    "missing dictionary": (remove_dictionary, ["transportProperties"]),
    "ledger precision out of range": (
        ledger_precision_out_of_range, ["writePrecision", "controlDict"]
    ),
    "unknown scheme": (unknown_scheme, ["vanLear", "vanLeer"]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input(written, name):
    breakage, words = CASES[name]
    breakage(written)
    before = digest(written)
    times = sorted(p.name for p in written.iterdir() if p.name[0].isdigit())

    result = run(["hybridInterFoam"], written, check=False,
                 log="log.broken")

    assert result.returncode != 0
    assert "FOAM FATAL" in result.output
    for word in words:
        assert word in result.output, (word, result.tail())
    assert digest(written) == before
    after = sorted(p.name for p in written.iterdir() if p.name[0].isdigit())
    assert after == times
