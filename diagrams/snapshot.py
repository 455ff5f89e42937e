"""Writes what the cameras see at one moment of a simulation, as PNG files."""

from pathlib import Path

import cv2
import numpy as np

CAMERAS = ("wrist_camera", "global_camera")


def rgb_of(image) -> np.ndarray:
    """The RGB pixels (height x width x 3, uint8) of a Drake ImageRgba8U."""
    return np.array(image.data[:, :, :3], copy=True)


def write_png(path: Path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write {path}")


def write_snapshots(station, station_context, out_dir: Path) -> list[Path]:
    """Renders both cameras of `station` in `station_context` and writes <camera>.png into out_dir."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for camera in CAMERAS:
        path = out_dir / f"{camera}.png"
        write_png(path, rgb_of(station.GetOutputPort(f"{camera}.rgb_image").Eval(station_context)))
        written.append(path)
    return written
