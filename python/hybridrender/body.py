"""The rigid body of a case as a triangle mesh at each write time.

Its shape is the one the solver reads (constant/<properties>, named by
the rigidBodyPenalisation fvOption: a sphere of a radius or a box of three
lengths, in the body's frame about its centre of mass); its pose at a time
is the state the solver wrote there (<time>/uniform/rigidBodyState:
centre and orientation, body to global), else the row of the per-step
log (postProcessing/rigidBody/<start>/rigidBody.dat: centre and unit
quaternion) closest in time.
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .case import RenderError

FV_OPTIONS = ("system/fvOptions", "constant/fvOptions")
BODY_TYPE = "rigidBodyPenalisation"


def foam_file(path):
    """A parsed OpenFOAM dictionary (foamlib), or a RenderError."""
    from foamlib import FoamFile
    try:
        data = FoamFile(path)
        data.keys()
    except Exception as err:    # foamlib's parse errors have no one base
        raise RenderError(f"cannot read {path}: {err}") from None
    return data


def entry(data, key, path, kind=float, shape=None):
    """data[key] as a float array of this shape, or a RenderError naming
    the file and entry."""
    try:
        value = np.asarray(data[key], dtype=kind)
    except (KeyError, TypeError, ValueError):
        raise RenderError(f"{path}: entry '{key}' missing or not a "
                          f"number{'' if shape is None else ' list'}") \
            from None
    if shape is not None and value.shape != shape:
        raise RenderError(f"{path}: entry '{key}' is {value.tolist()}, "
                          f"not {shape[0]} numbers")
    return value


@dataclass
class Shape:
    """A sphere (radius) or a box (lengths), about the centre of mass."""
    kind: str
    size: np.ndarray

    def extent(self):
        """The largest distance of the shape from its centre."""
        if self.kind == "sphere":
            return float(self.size[0])
        return float(0.5 * np.linalg.norm(self.size))

    def mesh(self):
        """The shape in the body's frame as a triangulated pyvista mesh."""
        import pyvista as pv
        if self.kind == "sphere":
            surface = pv.Sphere(radius=float(self.size[0]),
                                theta_resolution=48, phi_resolution=24)
        else:
            half = 0.5 * self.size
            surface = pv.Box(bounds=(-half[0], half[0], -half[1], half[1],
                                     -half[2], half[2]))
        return surface.triangulate()


def find_shape(root):
    """The body's Shape, or None when no fvOption is a rigid body."""
    for name in FV_OPTIONS:
        path = root / name
        if not path.is_file():
            continue
        options = foam_file(path)
        for key in options.keys():
            option = options[key]
            if not hasattr(option, "keys") or "type" not in option:
                continue
            if option["type"] != BODY_TYPE:
                continue
            coeffs = option.get(f"{BODY_TYPE}Coeffs", {})
            props = coeffs.get("properties", "rigidBodyProperties") \
                if hasattr(coeffs, "get") else "rigidBodyProperties"
            return read_shape(root / "constant" / str(props))
    return None


def read_shape(path):
    """The shape{} of a rigidBodyProperties file."""
    if not path.is_file():
        raise RenderError(f"no {path} (the rigid body's properties)")
    shape = foam_file(path).get("shape")
    if not hasattr(shape, "keys"):
        raise RenderError(f"{path}: no sub-dictionary 'shape'")
    kind = shape.get("type")
    if kind == "sphere":
        return Shape("sphere", entry(shape, "radius", path).reshape(1))
    if kind == "box":
        return Shape("box", entry(shape, "length", path, shape=(3,)))
    raise RenderError(f"{path}: shape type '{kind}' is not drawn (sphere "
                      "or box)")


def quaternion_matrix(w, x, y, z):
    """The rotation of a unit quaternion."""
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


class Body:
    """A rigid body's shape and its poses over a run."""

    def __init__(self, root, shape):
        self.root = Path(root)
        self.shape = shape
        self._log = None

    def log(self):
        """Rows (time, centre, quaternion) of every rigidBody.dat, the
        later start's rows replacing the earlier's from its start on."""
        if self._log is None:
            rows = np.zeros((0, 8))
            folder = self.root / "postProcessing" / "rigidBody"
            for path in sorted(folder.glob("*/rigidBody.dat"),
                               key=lambda p: float(p.parent.name)):
                data = np.loadtxt(path, comments="#", ndmin=2)
                if data.size == 0:
                    continue
                if data.shape[1] < 11:
                    raise RenderError(f"{path}: {data.shape[1]} columns, "
                                      "not time, centre, velocity and "
                                      "quaternion")
                data = data[:, [0, 1, 2, 3, 7, 8, 9, 10]]
                rows = np.vstack([rows[rows[:, 0] < data[0, 0]], data])
            self._log = rows
        return self._log

    def pose(self, time, name):
        """(centre, rotation) at a write time, or None if neither the
        state nor the log has it."""
        path = self.root / name / "uniform" / "rigidBodyState"
        if path.is_file():
            state = foam_file(path)
            centre = entry(state, "centre", path, shape=(3,))
            rotation = entry(state, "orientation", path, shape=(9,))
            return centre, rotation.reshape(3, 3)
        rows = self.log()
        if not len(rows):
            return None
        row = rows[int(np.argmin(np.abs(rows[:, 0] - time)))]
        q = row[4:8] / max(np.linalg.norm(row[4:8]), 1e-300)
        return row[1:4], quaternion_matrix(*q)

    def mesh(self, time, name):
        """The body's surface at a write time (global coordinates), or
        None where its pose is unknown."""
        pose = self.pose(time, name)
        if pose is None:
            return None
        centre, rotation = pose
        surface = self.shape.mesh()
        surface.points = surface.points @ rotation.T + centre
        # Sharp edges (a box's) split: each face its own normals
        return surface.compute_normals(
            cell_normals=False, auto_orient_normals=True,
            split_vertices=True, feature_angle=45.0)


def find_body(root):
    """The case's rigid body, or None."""
    shape = find_shape(Path(root))
    return None if shape is None else Body(root, shape)
