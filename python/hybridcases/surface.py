"""Cases of the liquid surface tests (tests/test_surface*.py) and of
bench/memcheck: a unit cube of hex cells, and the polyDualMesh box with
particles in its polyhedra (issue 14)."""

import re
import subprocess
from pathlib import Path

import numpy as np


FOAM_HEADER = (
    "FoamFile {{ version 2.0; format ascii; class dictionary; "
    "object {}; }}\n"
)

CONTROL = """application hybridSurface;
startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl timeStep; writeInterval 1; writeFormat ascii;
writePrecision 12; timeFormat general; timePrecision 6;
"""

SCHEMES = """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""

BLOCKMESH = """vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0)
          (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) ({n} {n} {n}) simpleGrading (1 1 1));
boundary
(
    walls
    {{
        type wall;
        faces ((0 3 2 1) (4 5 6 7) (0 1 5 4) (2 3 7 6) (0 4 7 3) (1 2 6 5));
    }}
);
"""


def run(args, cwd):
    """Run an application in a case, its output to log.<app>; its output,
    or RuntimeError with the output's tail if it fails."""
    args = [str(a) for a in args]
    proc = subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True,
                          stdin=subprocess.DEVNULL)
    (Path(cwd) / f"log.{Path(args[0]).name}").write_text(proc.stdout)
    if proc.returncode:
        raise RuntimeError(
            f"{' '.join(args)} failed in {cwd} (exit {proc.returncode}):\n"
            + "\n".join(proc.stdout.splitlines()[-40:]))
    return proc.stdout


def make_cube(case, n):
    """A unit cube of n^3 hex cells (blockMesh), no fields."""
    system = Path(case) / "system"
    system.mkdir(parents=True)
    for name, body in (
        ("controlDict", CONTROL),
        ("fvSchemes", SCHEMES),
        ("fvSolution", ""),
        ("blockMeshDict", BLOCKMESH.format(n=n)),
    ):
        (system / name).write_text(FOAM_HEADER.format(name) + body)
    run(["blockMesh"], cwd=case)
    return Path(case)


ALPHA = """dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField {{ {patch} {{ type zeroGradient; }} }}
"""

SETFIELDS = """defaultFieldValues (volScalarFieldValue alpha.water 0);
regions
(
    boxToCell
    {{
        box (-1 -1 -1) (2 {depth} 2);
        fieldValues (volScalarFieldValue alpha.water 1);
    }}
);
"""

N = 12
DEPTH = 0.3
# setFields fills the dual cells whose centres (the points i/N of the box
# before polyDualMesh) lie below DEPTH: the water ends on the dual faces
# half way to the next point
POOL_TOP = (np.floor(DEPTH * N) + 0.5) / N


def write_cloud(case, time, positions, volumes, cloud="sphCloud"):
    """positions (with cell -1: located on reading) and volume of a cloud
    in <time>/lagrangian/<cloud>, as the solver writes them, and the
    cloud's uniform properties saying that the positions are to be read
    (geometry positions; without them the reader looks for coordinates)."""
    folder = Path(case) / time / "lagrangian" / cloud
    folder.mkdir(parents=True)
    header = (
        "FoamFile {{ version 2.0; format ascii; class {cls}; "
        "location \"{loc}\"; object {obj}; }}\n"
    )
    uniform = Path(case) / time / "uniform" / "lagrangian" / cloud
    uniform.mkdir(parents=True)
    (uniform / "cloudProperties").write_text(
        header.format(cls="dictionary", loc=str(uniform.relative_to(case)),
                      obj="cloudProperties")
        + "geometry positions;\n"
    )
    loc = f"{time}/lagrangian/{cloud}"
    lines = "\n".join(f"({x:.9g} {y:.9g} {z:.9g}) -1"
                      for x, y, z in positions)
    (folder / "positions").write_text(
        header.format(cls="Cloud<passiveParticle>", loc=loc, obj="positions")
        + f"{len(positions)}\n(\n{lines}\n)\n"
    )
    values = " ".join(f"{v:.12g}" for v in volumes)
    (folder / "volume").write_text(
        header.format(cls="scalarField", loc=loc, obj="volume")
        + f"{len(volumes)}({values})\n"
    )


def edge_and_ball_particles(n):
    """Particles on a unit box of n^3 cells before polyDualMesh: a row in
    the air along the top edge (y = z = 1) and a row under the pool along
    the floor edge (y = z = 0), in the edge cells of the dual mesh (which
    are polyhedra, a quarter cell thick), and a ball in the air over the
    middle, in hexahedra.  Volumes: the particle spacing cubed."""
    dp = 1.0 / (4 * n)
    inset = 0.3 / n       # inside the edge cells (1/(2n) thick)
    xs = np.arange(0.2, 0.8, dp)
    top = [(x, 1 - inset, 1 - inset) for x in xs]
    floor = [(x, inset, inset) for x in xs]
    centre = np.array([0.5, 0.65, 0.5])
    k = np.arange(-6, 7) * dp
    grid = np.stack(np.meshgrid(k, k, k, indexing="ij"), -1).reshape(-1, 3)
    ball = [tuple(centre + g) for g in grid if np.linalg.norm(g) < 6 * dp]
    positions = top + floor + ball
    return positions, [dp**3] * len(positions), len(top) + len(floor)


def make_dual_box(case):
    """A unit box of 12^3 hex cells through polyDualMesh 60: a pool of
    depth 0.3 (setFields) and particles at time 0 in edge cells (above
    and below the water surface, away from the interface) and in a ball
    over the pool.  The case, its number of polyhedra, the particle
    volume and the number of particles in edge cells."""
    n = N
    case = make_cube(case, n)
    run(["polyDualMesh", "60", "-overwrite"], cwd=case)
    check = run(["checkMesh"], cwd=case)
    polyhedra = int(re.search(r"polyhedra:\s+(\d+)", check).group(1))
    assert polyhedra > 0
    (case / "0").mkdir()
    (case / "0/alpha.water").write_text(
        FOAM_HEADER.format("alpha.water").replace(
            "class dictionary", "class volScalarField")
        + ALPHA.format(patch="walls")
    )
    (case / "system/setFieldsDict").write_text(
        FOAM_HEADER.format("setFieldsDict") + SETFIELDS.format(depth=DEPTH)
    )
    run(["setFields"], cwd=case)
    positions, volumes, n_edge = edge_and_ball_particles(n)
    write_cloud(case, "0", positions, volumes)
    return case, polyhedra, np.sum(volumes), n_edge
