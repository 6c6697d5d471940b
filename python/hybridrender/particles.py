"""A write time's SPH particles and where they are: in the liquid (inside
the closed liquid surface of that time) or out of it (the spray)."""

from dataclasses import dataclass

import numpy as np


@dataclass
class Particles:
    """Positions, volumes and flags of one time's particles."""
    points: np.ndarray          # (n, 3) [m]
    volume: np.ndarray          # (n,) [m^3]
    velocity: np.ndarray        # (n, 3) [m/s]
    airborne: np.ndarray        # (n,) bool: the parcel's own flag
    in_liquid: np.ndarray       # (n,) bool: inside the liquid surface

    def __len__(self):
        return len(self.points)

    def radius(self):
        """The radius of a sphere of each particle's volume."""
        return np.cbrt(3 * np.maximum(self.volume, 0) / (4 * np.pi))


def empty():
    """No particles."""
    zero = np.zeros((0, 3))
    flag = np.zeros(0, dtype=bool)
    return Particles(zero, np.zeros(0), zero, flag, flag)


def point_array(cloud, name, n, width=None):
    """A point array of the cloud, zeros where foamToVTK wrote none."""
    if name in cloud.point_data:
        return np.asarray(cloud.point_data[name], dtype=float)
    return np.zeros((n, width) if width else n)


def enclosed(points, surface):
    """Whether each point is inside the closed surface (VTK's
    vtkSelectEnclosedPoints: a ray count against the triangles)."""
    if not len(points) or surface is None or surface.n_cells == 0:
        return np.zeros(len(points), dtype=bool)
    import pyvista as pv
    from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints
    select = vtkSelectEnclosedPoints()
    select.SetInputData(pv.PolyData(points))
    select.SetSurfaceData(surface)
    select.CheckSurfaceOff()
    select.Update()
    inside = pv.wrap(select.GetOutput())
    return np.asarray(inside.point_data["SelectedPoints"], dtype=bool)


def read_particles(path, surface):
    """The particles of a foamToVTK .vtp file (None: no file, none),
    classified against the liquid surface of the same time."""
    if path is None:
        return empty()
    import pyvista as pv
    cloud = pv.read(path)
    n = cloud.n_points
    if n == 0:
        return empty()
    points = np.asarray(cloud.points, dtype=float)
    return Particles(
        points=points,
        volume=point_array(cloud, "volume", n),
        velocity=point_array(cloud, "U", n, 3),
        airborne=point_array(cloud, "airborne", n) > 0.5,
        in_liquid=enclosed(points, surface),
    )
