"""The liquid surface on meshes whose cells are not all hexahedra (issue
14, item 1).

The fine lattice refines hexahedra only; other cells keep the coarse
field.  polyDualMesh of a box makes such cells along its edges (and on
some of its faces): a particle in one of them that is not otherwise an
active cell used to be written to index -1 of the list of non-hex cells
(hybridSurface died with "double free or corruption").  The cases are
made in temporary folders (python/hybridcases/surface.py); the particles
are written as the solver writes them (positions with their cells, -1:
found on reading).
"""

import re
import shutil
from pathlib import Path

import meshio
import numpy as np
import pytest

from conftest import NUMBER, mesh_checks, read_ledger, run
from hybridcases.surface import FOAM_HEADER, POOL_TOP, make_dual_box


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
