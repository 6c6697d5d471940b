"""The liquid surface as a product (issue 13): fewer, better triangles and
the PLY export with the velocity.

- The decimation (src/liquidSurface/surfaceDecimation) against the
  marching-tetrahedra surface it starts from, on the spheres of
  Test-liquidSurface (16^3 cells, refinement 2, particles, grid, half and
  half): a third of the triangles or fewer, still closed and manifold, the
  enclosed volume unchanged (the collapses keep it exactly, the flips are
  on flat stretches only), the area within 0.1 %, fewer slivers.
- The quality pass's guarantee (doc/surfaces.md, "The decimation"): on
  the surfaces of a real run, tutorials/sphereSplash's -test run (the
  pool and its wall caps, the falling sphere's cavity, the splash and its
  spray), no triangle with an angle below sliverAngle (10 degrees), the
  log counting none left, closed, the volume and area kept.
- writePly: exports/<case>/surface_<time>.ply beside the VTK files, the
  same points and triangles with the normals and the velocity: the grid's
  U where the surface comes from the grid, the particles' where it comes
  from particles; without the particles' U the run stops naming it.
"""

import re
import shutil

import meshio
import numpy as np
import pytest

from conftest import (
    CENTRE, RADIUS, copy_tutorial, measure, mesh_checks, run,
)
from hybridcases.surface import FOAM_HEADER, make_cube

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"

# The default sliverAngle [deg], and the write times of sphereSplash's
# -test run
SLIVER_ANGLE = 10
SPLASH_TIMES = ["0.2", "0.4", "0.6", "0.8", "1", "1.2"]


def min_angles(points, triangles):
    """Smallest angle [deg] of every triangle."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    lengths = np.sort(np.stack([np.linalg.norm(c - b, axis=1),
                                np.linalg.norm(a - c, axis=1),
                                np.linalg.norm(b - a, axis=1)], axis=1),
                      axis=1)
    s, m, l_ = lengths.T
    cos = (m**2 + l_**2 - s**2) / np.maximum(2 * m * l_, 1e-300)
    return np.degrees(np.arccos(np.clip(cos, -1, 1)))


def single_precision_slack(points, triangles):
    """Per triangle, how far [deg] an angle may read below its double
    precision value in a file of single-precision points: a rounding of
    each point by 2^-23 of its largest coordinate, twice, over the
    shortest edge."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    shortest = np.min(np.stack([np.linalg.norm(c - b, axis=1),
                                np.linalg.norm(a - c, axis=1),
                                np.linalg.norm(b - a, axis=1)], axis=1),
                      axis=1)
    ulp = 2.0**-23 * np.abs(points).max()
    return np.degrees(4 * ulp / np.maximum(shortest, 1e-300)) + 1e-4


def surface_of(cube, mode, decimate, path):
    """Test-liquidSurface's sphere: the printed volume and area (double
    precision) and the surface written to path (.vtp and .vtu)."""
    m = measure(cube, "-mode", mode, "-refinement", 2, "-radius", RADIUS,
                "-decimate", decimate, "-surface", path)
    volume, area = (float(x) for x in re.search(
        rf"enclosed volume, area +: ({NUMBER}) ({NUMBER})",
        m["output"]).groups())
    mesh = meshio.read(path.with_suffix(".vtu"))
    return volume, area, mesh.points.astype(float), mesh.cells_dict["triangle"]


@pytest.mark.parametrize("mode", ("particles", "grid", "half"))
def test_decimation_fewer_better_triangles(cubes, mode, tmp_path):  # noqa: F811
    """A third of marching tetrahedra's triangles or fewer, closed and
    manifold, the same enclosed volume (1e-9), the area within 0.1 %, the
    share of triangles with an angle below 10 degrees at most half."""
    v0, a0, p0, t0 = surface_of(cubes[16], mode, "false",
                                tmp_path / "tetrahedra.vtp")
    v1, a1, p1, t1 = surface_of(cubes[16], mode, "true",
                                tmp_path / "decimated.vtp")
    bad, _, _ = mesh_checks(p1, t1)
    slivers0 = np.mean(min_angles(p0, t0) < 10)
    slivers1 = np.mean(min_angles(p1, t1) < 10)
    print(f"{mode}: {len(t0)} -> {len(t1)} triangles, volume "
          f"{v1 / v0 - 1:+.2e}, area {a1 / a0 - 1:+.4%}, below 10 degrees "
          f"{slivers0:.1%} -> {slivers1:.1%}, bad edges {bad}")
    assert len(t1) <= len(t0) / 3
    assert bad == 0
    assert v1 == pytest.approx(v0, rel=1e-9)
    assert a1 == pytest.approx(a0, rel=1e-3)
    assert slivers1 <= 0.5 * slivers0
    assert np.all(min_angles(p1, t1)
                  >= SLIVER_ANGLE - single_precision_slack(p1, t1))


def reported(output):
    """(triangles, enclosed volume, area) per surface a log reports, and
    the triangles left below sliverAngle."""
    surfaces = [
        (int(n), float(v), float(a)) for n, v, a in re.findall(
            r"triangles +: (\d+)(?: \(\d+ extracted\))?\s+"
            rf"enclosed volume, area +: ({NUMBER}) ({NUMBER})",
            output,
        )
    ]
    left = [int(n) for n in re.findall(r"slivers +: (\d+) triangles", output)]
    return surfaces, left


@pytest.fixture(scope="module")
def sphere_splash(tmp_path_factory):
    """tutorials/sphereSplash's -test run (24 x 24 x 36 cells, 1.2 s: the
    fall, the impact and the splash) with its surfaces at the defaults
    (the Allrun's hybridSurface), moved to postProcessing/decimated, and
    the marching tetrahedra's surfaces of the same times (decimate
    false)."""
    case = copy_tutorial("sphereSplash", tmp_path_factory.mktemp("product"))
    run(["./Allrun", "-test"], case, log="log.Allrun", timeout=900)
    decimated = (case / "log.hybridSurface").read_text()
    out = case / "postProcessing"
    shutil.move(out / "hybridSurface", out / "decimated")
    (case / "system/tetrahedraDict").write_text(
        FOAM_HEADER.format("tetrahedraDict") + "decimate false;\n")
    tetrahedra = run(["hybridSurface", "-noZero", "-dict",
                      "system/tetrahedraDict"], cwd=case,
                     log="log.tetrahedra")
    return case, decimated, tetrahedra.output


@pytest.mark.slow
def test_decimation_no_sliver_on_a_splash(sphere_splash):
    """The guarantee on a real run's surfaces: no triangle with an angle
    below sliverAngle (in the files, less the single precision's slack),
    the log's count of those left 0 at every write time; closed and
    manifold; the enclosed volume and the area as the marching
    tetrahedra's (to the log's 8 digits, and 0.1 %); a fifth of their
    triangles or fewer."""
    case, decimated, tetrahedra = sphere_splash
    ours, left = reported(decimated)
    theirs, _ = reported(tetrahedra)
    assert len(ours) == len(theirs) == len(SPLASH_TIMES)
    for t, (n1, v1, a1), (n0, v0, a0) in zip(SPLASH_TIMES, ours, theirs):
        mesh = meshio.read(
            case / "postProcessing/decimated" / t / "hybridSurface.vtu")
        points = mesh.points.astype(float)
        triangles = mesh.cells_dict["triangle"]
        angles = min_angles(points, triangles)
        slack = single_precision_slack(points, triangles)
        bad, _, _ = mesh_checks(points, triangles)
        print(f"t = {t}: {n0} -> {n1} triangles, smallest angle "
              f"{angles.min():.3f} deg, {np.sum(angles < SLIVER_ANGLE)} "
              f"below {SLIVER_ANGLE} in the file, volume {v1 / v0 - 1:+.1e},"
              f" area {a1 / a0 - 1:+.4%}, bad edges {bad}")
        assert np.all(angles >= SLIVER_ANGLE - slack), t
        assert len(triangles) == n1
        assert bad == 0
        assert v1 == pytest.approx(v0, rel=1e-7)
        assert a1 == pytest.approx(a0, rel=1e-3)
        assert n1 <= n0 / 5
    assert left == [0] * len(SPLASH_TIMES)


GRID_U = np.array([1.0, 0.0, 0.0])
PARTICLE_U = np.array([0.0, 0.0, 2.0])


@pytest.fixture
def ply_case(tmp_path):
    """The half-and-half sphere (grid below its centre, particles above) at
    time 0 with a uniform grid U and another uniform particle U."""
    case = make_cube(tmp_path / "ply", 16)
    result = run(["Test-liquidSurface", "-case", case, "-mode", "half",
                  "-write", "-radius", RADIUS], cwd=case)
    n = int(re.search(r"particles (\d+)", result.output).group(1))
    (case / "0/U").write_text(
        FOAM_HEADER.replace("dictionary", "volVectorField").format("U")
        + "dimensions [0 1 -1 0 0 0 0];\n"
        "internalField uniform (1 0 0);\n"
        'boundaryField { ".*" { type fixedValue; value uniform (1 0 0); } }\n'
    )
    (case / "0/lagrangian/sphCloud/U").write_text(
        FOAM_HEADER.replace("dictionary", "vectorField").format("U")
        + f"{n}{{(0 0 2)}}\n"
    )
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict")
        + "refinement 2;\nwritePly true;\n")
    return case


def test_ply_export_with_velocity(ply_case):
    """exports/<case>/surface_0.ply: the .vtu's points, triangles and
    normals, and per point the velocity: the grid's U on the grid half,
    the particles' on the particle half."""
    case = ply_case
    run(["hybridSurface", "-time", "0"], cwd=case)
    ply = meshio.read(case / "exports" / case.name / "surface_0.ply")
    vtu = meshio.read(
        case / "postProcessing/hybridSurface/0/hybridSurface.vtu")
    assert np.array_equal(ply.points, vtu.points)
    assert np.array_equal(ply.cells_dict["triangle"],
                          vtu.cells_dict["triangle"])
    normals = np.stack([ply.point_data[f"n{c}"] for c in "xyz"], axis=1)
    assert np.allclose(normals, vtu.point_data["Normals"])
    u = np.stack([ply.point_data[f"v{c}"] for c in "xyz"], axis=1)

    height = (ply.points[:, 2] - CENTRE[2]) / RADIUS
    grid = height < -0.6
    particles = height > 0.4
    mean_top = u[particles].mean(axis=0)
    exact = np.mean(
        np.linalg.norm(u[particles] - PARTICLE_U, axis=1) < 1e-3)
    print(f"{len(u)} points: {grid.sum()} on the grid half, velocity "
          f"{np.abs(u[grid] - GRID_U).max():.2e} from the grid's; "
          f"{particles.sum()} on the particle half, mean {mean_top}, "
          f"{exact:.1%} at the particles' U")
    assert grid.sum() > 50 and particles.sum() > 50
    assert np.allclose(u[grid], GRID_U, atol=1e-5)
    assert np.allclose(mean_top, PARTICLE_U, atol=0.1)
    assert exact > 0.8
    # every velocity a blend of the two
    assert np.all(u[:, 1] == 0)
    assert np.allclose(u[:, 0] / GRID_U[0] + u[:, 2] / PARTICLE_U[2], 1,
                       atol=1e-5)


def test_ply_needs_particle_velocity(ply_case):
    """Particles without U on disk: a FatalError naming the field, no
    PLY."""
    case = ply_case
    (case / "0/lagrangian/sphCloud/U").unlink()
    result = run(["hybridSurface", "-time", "0"], cwd=case, check=False)
    assert result.returncode != 0
    assert "no vector field 'U'" in result.output
    assert not (case / "exports" / case.name / "surface_0.ply").exists()
    shutil.rmtree(case / "0/lagrangian")
    (case / "0/U").unlink()
    result = run(["hybridSurface", "-time", "0"], cwd=case, check=False)
    assert result.returncode != 0
    assert "Entry 'writePly': no volVectorField 'U'" in result.output
