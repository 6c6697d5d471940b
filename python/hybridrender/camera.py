"""One camera for every frame of a case, framing the action: the body
over the whole run and the particles out of the liquid, else the liquid
surface, seen from an elevation and azimuth about the axis against
gravity."""

from dataclasses import dataclass

import numpy as np

VIEW_ANGLE = 30.0           # VTK's default vertical view angle [deg]
PICTURE_AXES = {"z": [0, 1, 2], "x": [1, 2, 0], "y": [2, 0, 1]}


@dataclass
class Camera:
    position: np.ndarray
    focus: np.ndarray
    up: np.ndarray

    def apply(self, plotter):
        plotter.camera.position = tuple(self.position)
        plotter.camera.focal_point = tuple(self.focus)
        plotter.camera.up = tuple(self.up)
        plotter.camera.view_angle = VIEW_ANGLE
        plotter.reset_camera_clipping_range()


def union(boxes):
    """The box (low, high) holding every (low, high) given, or None."""
    boxes = [b for b in boxes if b is not None]
    if not boxes:
        return None
    return (np.min([b[0] for b in boxes], axis=0),
            np.max([b[1] for b in boxes], axis=0))


def box_of(points):
    """The box of a set of points, or None for no points."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    if not len(points):
        return None
    return points.min(axis=0), points.max(axis=0)


def case_vector(picture, up):
    """A vector given in picture axes (the up axis last) in case axes
    (a cyclic permutation: nothing mirrored)."""
    vector = np.zeros(3)
    vector[PICTURE_AXES[up]] = picture
    return vector


def frame_action(action, domain, up, elevation, azimuth, aspect,
                 least=0.3):
    """The camera seeing the action box whole (or the domain's where
    there is no action), each side at least `least` times the domain's
    largest, from this elevation and azimuth [deg], for a picture of
    width/height `aspect`."""
    box = action or domain
    if box is None:
        box = (np.zeros(3), np.ones(3))
    low, high = (np.asarray(v, dtype=float) for v in box)
    scale = np.ptp(np.array(domain), axis=0).max() if domain else \
        np.ptp(np.array([low, high]), axis=0).max()
    extent = np.maximum(high - low, least * max(scale, 1e-12))
    focus = 0.5 * (low + high)
    radius = 0.5 * np.linalg.norm(extent)
    el, az = np.radians(elevation), np.radians(azimuth)
    direction = case_vector(
        [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], up)
    half = np.radians(VIEW_ANGLE / 2)
    if aspect < 1:
        half = np.arctan(np.tan(half) * aspect)
    distance = radius / np.sin(half)
    return Camera(position=focus + distance * direction, focus=focus,
                  up=case_vector([0, 0, 1], up))
