"""The camera model: how pixels and the horizontal planes of the scene map to each other, and the images a camera
gives."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform
from pydrake.systems.sensors import ImageRgba8U


@dataclass(frozen=True)
class CameraModel:
    """A pinhole camera as Drake's RgbdSensor renders it: pixel (col, row) is sampled at (col + 0.5, row + 0.5)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    # The image's first rows that the camera's own mount hides (the wrist camera's: the gripper in front of it), so
    # that an edge there is the mount's, not the scene's.
    hidden_top: int = 0


class Projector:
    """A camera at its pose X_WC: where the rays through pixels meet the scene's horizontal planes, and back."""

    def __init__(self, camera: CameraModel, X_WC: RigidTransform):
        self.camera, self.X_WC = camera, X_WC
        self._R_WC = X_WC.rotation().matrix()
        self._p_WC = X_WC.translation()
        # The ray through pixel (col, row) goes along R_WC [(col + 0.5 - cx) / fx, (row + 0.5 - cy) / fy, 1]: an
        # affine map of the pixel, (col, row) @ A + b.
        to_camera = np.array([[1 / camera.fx, 0.0], [0.0, 1 / camera.fy],
                              [(0.5 - camera.cx) / camera.fx, (0.5 - camera.cy) / camera.fy]])
        self._A, self._b = to_camera[:2] @ self._R_WC[:, :2].T, to_camera[2] @ self._R_WC[:, :2].T + self._R_WC[:, 2]

    def rays(self, pixels: np.ndarray) -> Rays:
        """The rays through pixel indices (N x 2, col and row)."""
        return Rays(self._p_WC, np.asarray(pixels, dtype=float).reshape(-1, 2) @ self._A + self._b)

    def to_plane(self, pixels: np.ndarray, z: float) -> np.ndarray:
        """Where the rays through pixel indices (N x 2, col and row) meet the horizontal plane at height z: (N x 2)
        x and y in W. Rays that do not go down to the plane give NaN."""
        return self.rays(pixels).at(z)

    def to_pixels(self, xy: np.ndarray, z: float) -> np.ndarray:
        """The image coordinates (N x 2, col and row, continuous: pixel (c, r) covers [c, c + 1)) of points of the
        plane at height z."""
        return self._image_coordinates(self._in_camera(xy, z))

    def sees(self, xy: np.ndarray, z: float, margin: float = 0.0) -> bool:
        """Whether the points (N x 2) of the plane at height z are in front of the camera and in its image, at
        least `margin` pixels inside its border."""
        p_C = self._in_camera(xy, z)
        if np.any(p_C[2] <= 0):
            return False
        u, v = self._image_coordinates(p_C).T
        camera = self.camera
        return bool(np.all((margin <= u) & (u <= camera.width - margin))
                    and np.all((margin <= v) & (v <= camera.height - margin)))

    def _in_camera(self, xy: np.ndarray, z: float) -> np.ndarray:
        """p_C (3 x N) of points of the plane at height z."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        return self._R_WC.T @ (np.column_stack([xy, np.full(len(xy), z)]) - self._p_WC).T

    def _image_coordinates(self, p_C: np.ndarray) -> np.ndarray:
        camera = self.camera
        return np.column_stack([camera.fx * p_C[0] / p_C[2] + camera.cx, camera.fy * p_C[1] / p_C[2] + camera.cy])

    def pixel_size(self, z: float) -> float:
        """About how long a pixel is on the plane at height z, below the camera's centre (metres)."""
        return float(abs(self._p_WC[2] - z) / self.camera.fx)


class Rays:
    """Rays from the camera's centre `origin` along `directions` (N x 3, in W): where they meet the scene's
    horizontal planes (each plane's points kept once found: the base and the top of an object are asked for
    more than once). Seen from the camera, a plane's points are those of another plane on the same side of it
    scaled about the point below the camera, so that only the first plane needs the directions."""

    def __init__(self, origin: np.ndarray, directions: np.ndarray):
        self._origin, self._directions, self._found, self._missed = origin, directions, {}, {}

    def at(self, z: float) -> np.ndarray:
        """Where the rays meet the plane at height z (N x 2, x and y in W; NaN for a ray that does not go down to
        it)."""
        if z not in self._found:
            height = z - self._origin[2]
            known = next((k for k in self._found if (k - self._origin[2]) * height > 0), None)
            if known is not None:
                self._found[z] = self._origin[:2] + (self._found[known] - self._origin[:2]) * (
                    height / (known - self._origin[2]))
                self._missed[z] = self._missed[known]
            else:
                d = self._directions
                hits = d[:, 2] * height > 0
                s = np.divide(height, d[:, 2], out=np.full(len(d), np.nan), where=hits)
                self._found[z], self._missed[z] = self._origin[:2] + s[:, None] * d[:, :2], not hits.all()
        return self._found[z]

    def misses(self, z: float) -> bool:
        """Whether some ray does not go down to the plane at height z."""
        self.at(z)
        return self._missed[z]


def pixels_to_plane(pixels: np.ndarray, camera: CameraModel, X_WC: RigidTransform, z: float) -> np.ndarray:
    """Projector(camera, X_WC).to_plane(pixels, z)."""
    return Projector(camera, X_WC).to_plane(pixels, z)


def plane_to_pixels(xy: np.ndarray, z: float, camera: CameraModel, X_WC: RigidTransform) -> np.ndarray:
    """Projector(camera, X_WC).to_pixels(xy, z)."""
    return Projector(camera, X_WC).to_pixels(xy, z)


def rows_hidden_by_boxes(camera: CameraModel, boxes_C, near: float) -> int:
    """How many of the image's first rows the boxes (each (R_CB, p_CB, half sizes) in the camera's frame C: +z along
    the optical axis, +y down the image) hide, of their parts beyond the near clipping plane z = `near` (what a
    renderer draws): one past the lowest row whose pixel centre one of them covers, where it overlaps the image."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    edges = [(i, j) for i in range(8) for j in range(i + 1, 8) if np.count_nonzero(signs[i] != signs[j]) == 1]
    rows = 0
    for R_CB, p_CB, half in boxes_C:
        corners = (signs * np.asarray(half)) @ np.asarray(R_CB).T + np.asarray(p_CB)
        kept = [c for c in corners if c[2] >= near]
        for i, j in edges:  # where an edge crosses the near plane
            a, b = corners[i], corners[j]
            if (a[2] - near) * (b[2] - near) < 0:
                kept.append(a + (near - a[2]) / (b[2] - a[2]) * (b - a))
        if not kept:
            continue
        p = np.array(kept)
        u = camera.fx * p[:, 0] / p[:, 2] + camera.cx
        v = camera.fy * p[:, 1] / p[:, 2] + camera.cy
        if u.max() < 0 or u.min() > camera.width or v.min() > camera.height:
            continue
        # Rows 0 .. r-1 have their centres (row + 0.5) at or above the box's lowest point.
        rows = max(rows, int(np.clip(np.floor(v.max() + 0.5), 0, camera.height)))
    return rows


def checked_pixels(image, camera: CameraModel, port: str) -> np.ndarray:
    """The pixels (height x width x RGBA) of an image from `port`, which must be an ImageRgba8U of the camera's
    size."""
    if not isinstance(image, ImageRgba8U):
        raise ValueError(f"{port}: expected an ImageRgba8U (8-bit RGBA) image, got {type(image).__name__}")
    if (image.width(), image.height()) != (camera.width, camera.height):
        raise ValueError(f"{port}: expected a {camera.width}x{camera.height} image (the scenario's camera), "
                         f"got {image.width()}x{image.height()}")
    return image.data
