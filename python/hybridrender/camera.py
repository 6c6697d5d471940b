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
                 least=0.3, margin=1.08):
    """The camera seeing the action box whole (or the domain's where
    there is no action), each side at least `least` times the domain's
    largest, from this elevation and azimuth [deg], for a picture of
    width/height `aspect`: the box's corners centred in the picture and
    the nearest distance that keeps them all in it (with a margin)."""
    box = action or domain
    if box is None:
        box = (np.zeros(3), np.ones(3))
    low, high = (np.asarray(v, dtype=float) for v in box)
    scale = np.ptp(np.array(domain), axis=0).max() if domain else \
        np.ptp(np.array([low, high]), axis=0).max()
    extent = np.maximum(high - low, least * max(scale, 1e-12))
    centre = 0.5 * (low + high)
    el, az = np.radians(elevation), np.radians(azimuth)
    direction = case_vector(
        [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], up)
    vertical = case_vector([0, 0, 1], up)
    right = np.cross(vertical, direction)
    if np.linalg.norm(right) < 1e-9:            # looking straight down
        right = case_vector([np.sin(az), -np.cos(az), 0], up)
    right /= np.linalg.norm(right)
    upward = np.cross(direction, right)
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1)
                      for k in (-1, 1)])
    corners = 0.5 * signs * extent
    across, along = corners @ right, corners @ upward
    focus = centre + 0.5 * (across.max() + across.min()) * right \
        + 0.5 * (along.max() + along.min()) * upward
    corners = centre + corners - focus
    tan_v = np.tan(np.radians(VIEW_ANGLE / 2))
    tan_h = tan_v * aspect
    depth = corners @ direction
    distance = margin * np.max(np.maximum(
        depth + np.abs(corners @ upward) / tan_v,
        depth + np.abs(corners @ right) / tan_h))
    return Camera(position=focus + distance * direction, focus=focus,
                  up=vertical)
