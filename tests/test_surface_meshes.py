"""The liquid surface on meshes whose cells are not all hexahedra (issue
14, item 1).

The fine lattice refines hexahedra only; other cells keep the coarse
field.  polyDualMesh of a box makes such cells along its edges (and on
some of its faces): a particle in one of them that is not otherwise an
active cell used to be written to index -1 of the list of non-hex cells
(hybridSurface died with "double free or corruption").  The cases are
made here, in temporary folders; the particles are written as the solver
writes them (positions with their cells, -1: found on reading).
"""

import re
import shutil
from pathlib import Path

import meshio
import numpy as np
import pytest

from conftest import read_ledger, run
from test_surface import FOAM_HEADER, NUMBER, make_cube, mesh_checks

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
    polyhedra = int(re.search(r"polyhedra:\s+(\d+)", check.output).group(1))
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


@pytest.fixture(scope="module")
def dual_box(tmp_path_factory):
    """The polyDualMesh box (make_dual_box), made once for the module."""
    return make_dual_box(tmp_path_factory.mktemp("dual") / "box")


def test_particles_in_unrefined_cells(dual_box):
    """Particles in non-hex cells that are neither interface cells nor
    next to other particles: hybridSurface exits 0, counts and names the
    cells it does not refine, keeps every particle's volume (splat volume
    equals the particle volume), and the surface is closed and manifold;
    it encloses the pool and the ball, the edge particles (each far
    below a cell's volume) staying in their cells' coarse liquid."""
    case, polyhedra, particle_volume, n_edge = dual_box
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict") + "refinement 2;\n")
    result = run(["hybridSurface"], cwd=case, check=False)
    print(result.tail(30))
    assert result.returncode == 0, result.tail()

    match = re.search(r"(\d+) active cells are not hexahedra", result.output)
    assert match, result.tail()
    n_unrefined = int(match.group(1))
    print(f"{n_unrefined} of {polyhedra} polyhedra active, "
          f"{n_edge} particles in edge cells")
    assert 0 < n_unrefined <= polyhedra
    # named: their shapes and the first cell labels
    shapes = re.search(r"unrefined cells: (\d+) polyhedra", result.output)
    assert shapes and int(shapes.group(1)) == n_unrefined
    labels = re.search(r"cell labels: ([\d ]+) \.\.\.", result.output)
    assert labels and len(labels.group(1).split()) == 8
    assert "lost" not in result.output and "outside the mesh" \
        not in result.output
    splat = float(re.search(
        rf"particle volume splat +: ({NUMBER})", result.output).group(1))
    assert splat == pytest.approx(particle_volume, rel=1e-6)

    surface = meshio.read(
        case / "postProcessing/hybridSurface/0/hybridSurface.vtu")
    triangles = surface.cells_dict["triangle"]
    bad, volume, area = mesh_checks(surface.points.astype(float), triangles)
    print(f"{len(triangles)} triangles, bad edges {bad}, volume {volume:.6g}"
          f" (pool {POOL_TOP:.6g}, particles {particle_volume:.6g})")
    assert bad == 0
    assert volume == pytest.approx(POOL_TOP + particle_volume, rel=0.005)


# ---------------------------------------------------------------------------
# A snappyHexMesh mesh around a body (issue 7)

SNAPPY = Path(__file__).resolve().parent / "cases" / "snappySphere3D"
WRITE_TIMES = ("0.025", "0.05")


@pytest.fixture(scope="module")
def snappy_sphere(tmp_path_factory):
    """tests/cases/snappySphere3D meshed (blockMesh, snappyHexMesh) and run
    (hybridInterFoam, then hybridSurface on every write time).  The mesh
    is snappyHexMesh's castellated one (cut and refined, not snapped):
    snapped, it has cells of small determinant and concave cells, and
    stock interFoam diverges on it too (the case's snappyHexMeshDict)."""
    case = tmp_path_factory.mktemp("snappy") / "snappySphere3D"
    shutil.copytree(SNAPPY, case)
    shutil.copytree(case / "0.orig", case / "0")
    run(["blockMesh"], cwd=case)
    run(["snappyHexMesh", "-overwrite"], cwd=case)
    check = run(["checkMesh"], cwd=case)
    run(["setFields"], cwd=case)
    solver = run(["hybridInterFoam"], cwd=case, check=False)
    surface = run(["hybridSurface", "-noZero"], cwd=case, check=False)
    return case, check.output, solver, surface


def test_snappy_mesh_has_polyhedra(snappy_sphere):
    """The mesh is hex-dominant with polyhedra where the refinement around
    the sphere steps from level 0 to 1, and has the sphere as a wall."""
    _, check, _, _ = snappy_sphere
    cells = {k: int(re.search(rf"{k}:\s+(\d+)", check).group(1))
             for k in ("hexahedra", "polyhedra")}
    total = int(re.search(r"cells:\s+(\d+)", check).group(1))
    print(f"{total} cells: {cells['hexahedra']} hexahedra, "
          f"{cells['polyhedra']} polyhedra")
    assert "Mesh OK" in check
    assert re.search(r"sphereWall\s+\d+\s+\d+\s+ok \(closed", check)
    assert cells["polyhedra"] > 0
    assert cells["hexahedra"] > 0.8 * total


def test_snappy_solver_cloud_and_ledger(snappy_sphere):
    """hybridInterFoam runs with its cloud (particles seeded over the
    sphere) and the volume ledger closes (drift below 1e-10 m^3, as in
    the other cases' tests; the alpha solver converged to 1e-14)."""
    case, _, solver, _ = snappy_sphere
    assert solver.returncode == 0, solver.tail()
    counts = [int(n) for n in re.findall(
        r"^Cloud sphCloud: particles = (\d+)", solver.output, flags=re.M)]
    ledger = read_ledger(case)
    liquid = ledger["cells"][0] + ledger["particles"][0]
    drift = np.abs(ledger["drift"]).max()
    print(f"at most {max(counts)} particles, ledger drift {drift:.3g} "
          f"of {liquid:.6g} m^3")
    assert max(counts) > 0
    assert ledger["particles"].max() > 0
    assert drift < 1e-10


def test_snappy_surface_closed_and_named(snappy_sphere):
    """hybridSurface exits 0 on every write time, names the cells it does
    not refine (polyhedra), and makes a closed, manifold surface that
    encloses the ledger's liquid within 4 % (the unrefined polyhedra
    keep the coarse field: -0.6 % and -2.6 % measured)."""
    case, _, _, surface = snappy_sphere
    assert surface.returncode == 0, surface.tail()
    named = re.findall(r"unrefined cells: (\d+) polyhedra", surface.output)
    assert len(named) == len(WRITE_TIMES)
    ledger = read_ledger(case)
    for t in WRITE_TIMES:
        mesh = meshio.read(
            case / "postProcessing/hybridSurface" / t / "hybridSurface.vtu")
        triangles = mesh.cells_dict["triangle"]
        bad, volume, area = mesh_checks(mesh.points.astype(float), triangles)
        row = np.argmin(np.abs(ledger["time"] - float(t)))
        liquid = ledger["cells"][row] + ledger["particles"][row]
        print(f"t = {t}: {len(triangles)} triangles, bad edges {bad}, "
              f"volume {volume:.6g} / ledger {liquid:.6g} "
              f"({volume / liquid - 1:+.3%})")
        assert bad == 0
        assert volume == pytest.approx(liquid, rel=0.04)
