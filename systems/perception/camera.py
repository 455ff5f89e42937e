"""The camera model: how pixels and the horizontal planes of the scene map to each other, and the images a camera
gives."""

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


def pixels_to_plane(pixels: np.ndarray, camera: CameraModel, X_WC: RigidTransform, z: float) -> np.ndarray:
    """Where the rays through pixel indices (N x 2, col and row) meet the horizontal plane at height z: (N x 2)
    x and y in W. Rays that do not go down to the plane give NaN."""
    pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
    d_C = np.stack([(pixels[:, 0] + 0.5 - camera.cx) / camera.fx,
                    (pixels[:, 1] + 0.5 - camera.cy) / camera.fy, np.ones(len(pixels))])
    d_W = X_WC.rotation().matrix() @ d_C
    p_WC = X_WC.translation()
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (z - p_WC[2]) / d_W[2]
    s = np.where(s > 0, s, np.nan)
    return (p_WC[:2, None] + s * d_W[:2]).T


def plane_to_pixels(xy: np.ndarray, z: float, camera: CameraModel, X_WC: RigidTransform) -> np.ndarray:
    """The image coordinates (N x 2, col and row, continuous: pixel (c, r) covers [c, c + 1)) of points of the
    plane at height z."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    p_W = np.column_stack([xy, np.full(len(xy), z)])
    p_C = X_WC.inverse().multiply(p_W.T)
    return np.column_stack([camera.fx * p_C[0] / p_C[2] + camera.cx, camera.fy * p_C[1] / p_C[2] + camera.cy])


def pixel_size(camera: CameraModel, X_WC: RigidTransform, z: float) -> float:
    """About how long a pixel is on the plane at height z, below the camera's centre (metres)."""
    return float(abs(X_WC.translation()[2] - z) / camera.fx)


def checked_pixels(image, camera: CameraModel, port: str) -> np.ndarray:
    """The pixels (height x width x RGBA) of an image from `port`, which must be an ImageRgba8U of the camera's
    size."""
    if not isinstance(image, ImageRgba8U):
        raise ValueError(f"{port}: expected an ImageRgba8U (8-bit RGBA) image, got {type(image).__name__}")
    if (image.width(), image.height()) != (camera.width, camera.height):
        raise ValueError(f"{port}: expected a {camera.width}x{camera.height} image (the scenario's camera), "
                         f"got {image.width()}x{image.height()}")
    return image.data
