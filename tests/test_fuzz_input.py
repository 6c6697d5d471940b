"""Fuzzing the project's dictionaries: nothing bad gets in silently.

A seeded generator takes one entry of one project dictionary at a time and
breaks it: deletes it, misspells its keyword, gives it the wrong type, or
an out-of-range or extreme value.  Each broken case then runs (two time
steps at most, with a timeout).  Every run must either succeed (the value
was valid after all) or stop with an OpenFOAM fatal error naming the file;
a misspelt keyword must always stop it.  No run may die of a signal, hang,
or change a file that was there before it started.

The default budget is small (``HYBRID_FUZZ_CASES``, default 40 cases, about
fifteen seconds; the first ten are in the fast set, the rest are marked
slow); ``HYBRID_FUZZ_CASES=400 ./Alltest --all -k fuzz`` tries more,
``HYBRID_FUZZ_SEED`` another sequence, and ``HYBRID_FUZZ_TALLY=file``
writes each case's outcome (error or ran) to file.  A failure prints the
mutation, so that it can be replayed by hand.

Left out on purpose: numbers beyond the double range (``1e400``), on which
OpenFOAM's own number reader stops with SIGFPE before the project sees the
dictionary.
"""

import os
import random
import shutil
from pathlib import Path

import pytest
from foamlib import FoamFile

from conftest import PROJECT, run

CASES_DIR = Path(__file__).resolve().parent / "cases"
N_CASES = int(os.environ.get("HYBRID_FUZZ_CASES", "40"))
TALLY = os.environ.get("HYBRID_FUZZ_TALLY")   # a file: one line per case
SEED = int(os.environ.get("HYBRID_FUZZ_SEED", "20261222"))

# (base case, the dictionary file, the application and its arguments)
TARGETS = [
    ("dropSplash2D", "constant/sphCloudProperties", ["hybridInterFoam"]),
    ("defaultCloud", "constant/sphCloudProperties", ["hybridInterFoam"]),
    ("dropSplash2D", "system/controlDict:volumeLedger", ["hybridInterFoam"]),
    ("rigidBody2D", "system/fvOptions", ["hybridInterFoam"]),
    ("rigidBody2D", "constant/rigidBodyProperties", ["hybridInterFoam"]),
    ("dropSplash2D", "system/hybridSurfaceDict",
     ["hybridSurface", "-time", "0"]),
]

HYBRID_SURFACE_DICT = """\
FoamFile
{
    version 2.0;
    format ascii;
    class dictionary;
    object hybridSurfaceDict;
}
field           alpha.water;
refinement      2;
isoValue        0.5;
kernelScale     2.5;
matchVolume     true;
closeBoundary   true;
"""

EXTREMES = [0, -1, 1e-300, 1e30, -1e30, 1e300, 3.5e9, 0.5, 2]
WRONG_TYPES = ["banana", [1, 2, 3], {"x": 1}, "yes", "none"]


def _prepare(root, name):
    case = root / name
    source = "dropSplash2D" if name == "defaultCloud" else name
    shutil.copytree(CASES_DIR / source, case)
    shutil.copytree(case / "0.orig", case / "0")
    control = FoamFile(case / "system" / "controlDict")
    control["endTime"] = 2 * float(control["deltaT"])
    control["maxDeltaT"] = float(control["deltaT"])
    if name == "defaultCloud":
        shutil.copy(PROJECT / "etc" / "caseDicts" / "sphCloudProperties",
                    case / "constant" / "sphCloudProperties")
    if source == "dropSplash2D":
        (case / "system" / "hybridSurfaceDict").write_text(
            HYBRID_SURFACE_DICT)
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


@pytest.fixture(scope="module")
def bases(tmp_path_factory):
    root = tmp_path_factory.mktemp("fuzzBases")
    return {name: _prepare(root, name)
            for name in ("dropSplash2D", "defaultCloud", "rigidBody2D")}


def _leaves(d, prefix=()):
    """Paths of every entry (sub-dictionaries too) of a nested dict."""
    for key, value in d.items():
        if key == "FoamFile":
            continue
        path = prefix + (key,)
        yield path
        if isinstance(value, dict):
            yield from _leaves(value, path)


def _misspell(rng, key):
    if len(key) < 3:
        return key + "x"
    i = rng.randrange(len(key) - 1)
    kind = rng.choice(["drop", "swap", "case"])
    if kind == "drop":
        return key[:i] + key[i + 1:]
    if kind == "swap" and key[i] != key[i + 1]:
        return key[:i] + key[i + 1] + key[i] + key[i + 2:]
    flipped = key[i].swapcase()
    if flipped == key[i]:
        return key[:i] + key[i + 1:]
    return key[:i] + flipped + key[i + 1:]


def _mutations(rng, n):
    """n (target index, entry path, kind, new keyword or value), seeded."""
    # The entries of each target, read from the unbroken dictionaries
    entries = []
    for base, spec, _ in TARGETS:
        source = "dropSplash2D" if base == "defaultCloud" else base
        fname, _, sub = spec.partition(":")
        if base == "defaultCloud":
            path = PROJECT / "etc" / "caseDicts" / "sphCloudProperties"
        elif fname.endswith("hybridSurfaceDict"):
            path = None
        else:
            path = CASES_DIR / source / fname
        if path is None:
            d = {"field": "alpha.water", "refinement": 2, "isoValue": 0.5,
                 "kernelScale": 2.5, "matchVolume": True,
                 "closeBoundary": True}
        else:
            d = FoamFile(path).as_dict()
            if sub:
                d = d[sub]
        entries.append(list(_leaves(d)))

    out = []
    for _ in range(n):
        t = rng.randrange(len(TARGETS))
        path = rng.choice(entries[t])
        kind = rng.choice(["delete", "misspell", "type", "value"])
        if kind == "misspell" and len(path) == 1 and \
                TARGETS[t][1].endswith("fvOptions"):
            kind = "delete"     # the option's own name is the user's choice
        if kind == "misspell":
            arg = _misspell(rng, path[-1])
        elif kind == "type":
            arg = rng.choice(WRONG_TYPES)
        elif kind == "value":
            arg = rng.choice(EXTREMES)
        else:
            arg = None
        out.append((t, path, kind, arg))
    return out


MUTATIONS = _mutations(random.Random(SEED), N_CASES)


def _apply(case, spec, path, kind, arg):
    fname, _, sub = spec.partition(":")
    f = FoamFile(case / fname)
    keys = ((sub,) if sub else ()) + tuple(path)
    d = f
    for k in keys[:-1]:
        d = d[k]
    last = keys[-1]
    if kind == "delete":
        del d[last]
    elif kind == "misspell":
        value = d[last]
        del d[last]
        d[arg] = value
    else:
        d[last] = arg


def _digest(case):
    return {
        str(p.relative_to(case)): p.read_bytes()
        for p in case.rglob("*")
        if p.is_file() and not p.name.startswith("log.")
        and p.relative_to(case).parts[0] not in ("constant", "system")
    }


@pytest.mark.parametrize(
    "index",
    [i if i < 10 else pytest.param(i, marks=pytest.mark.slow)
     for i in range(len(MUTATIONS))],
    ids=[f"{i}-{TARGETS[m[0]][0]}-{m[2]}-{'.'.join(map(str, m[1]))}"
         for i, m in enumerate(MUTATIONS)])
def test_fuzzed_dictionary(bases, tmp_path, index):
    t, path, kind, arg = MUTATIONS[index]
    base, spec, app = TARGETS[t]
    case = tmp_path / base
    shutil.copytree(bases[base], case)
    what = f"{spec} {'/'.join(map(str, path))}: {kind} {arg!r}"
    try:
        _apply(case, spec, path, kind, arg)
    except (KeyError, TypeError, ValueError) as err:
        pytest.skip(f"{what}: not expressible ({err})")
    before = _digest(case)

    result = run(app, case, check=False, timeout=90)

    out = result.output
    assert result.returncode >= 0, (
        f"{what}: killed by signal {-result.returncode}\n" + result.tail())
    if result.returncode != 0:
        assert "FOAM FATAL" in out, f"{what}: no fatal error\n" + result.tail()
        fname = Path(spec.partition(":")[0]).name
        assert fname in out, (
            f"{what}: the error does not name {fname}\n" + result.tail())
    if kind == "misspell":
        assert result.returncode != 0, (
            f"{what}: the misspelt keyword was accepted\n" + result.tail())
    after = _digest(case)
    changed = [k for k, v in before.items() if after.get(k) != v]
    assert not changed, f"{what}: changed {changed}"
    if TALLY:
        outcome = "error" if result.returncode else "ran"
        with open(TALLY, "a") as f:
            f.write(f"{index}\t{base}\t{kind}\t{outcome}\t{what}\n")
