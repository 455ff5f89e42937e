"""Writes what the cameras see at one moment of a simulation, as PNG files: the raw images and, given the
scenario, the same images with every detected object marked as in the paper's Fig. 4 (a dot at each corner of
its box, the min corner and the max corner larger, its id and class beside it)."""

from pathlib import Path

import cv2
import numpy as np

from diagrams.station import camera_model, global_camera_pose, scene_knowledge
from systems.baxter_names import WRIST_CAMERA_FRAME
from systems.perception import (
    CameraModel,
    Detection,
    Knowledge,
    assign_ids,
    detect_objects,
    merged_objects,
    plane_to_pixels,
)

CAMERAS = ("wrist_camera", "global_camera")
# RGB colours of the marks.
MIN_CORNER, MAX_CORNER, OTHER_CORNER = (255, 230, 0), (0, 230, 255), (255, 255, 255)
PART_CORNER, FREE_SPACE_CORNER = (255, 0, 255), (0, 200, 0)


def rgb_of(image) -> np.ndarray:
    """The RGB pixels (height x width x 3, uint8) of a Drake ImageRgba8U."""
    return np.array(image.data[:, :, :3], copy=True)


def write_png(path: Path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write {path}")


def write_snapshots(station, station_context, out_dir: Path, scenario=None) -> list[Path]:
    """Renders both cameras of `station` in `station_context` and writes <camera>.png into out_dir; with the
    scenario also <camera>_detections.png, the image with the objects perception finds in it."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    images = {camera: rgb_of(station.GetOutputPort(f"{camera}.rgb_image").Eval(station_context)) for camera in CAMERAS}
    written = []
    for camera in CAMERAS:
        written.append(out_dir / f"{camera}.png")
        write_png(written[-1], images[camera])
    if scenario is None:
        return written
    knowledge = scene_knowledge(scenario)
    plant = station.GetSubsystemByName("plant")
    # station_context is the station's own context, also when the station is part of a larger diagram.
    plant_context = station.GetSubsystemContext(plant, station_context)
    X_WWrist = plant.GetFrameByName(WRIST_CAMERA_FRAME).CalcPoseInWorld(plant_context)
    poses = {"global_camera": global_camera_pose(scenario.global_camera), "wrist_camera": X_WWrist}
    known = ()
    # The global camera first: the ids it gives name what the wrist camera sees too.
    for camera in ("global_camera", "wrist_camera"):
        model = camera_model(getattr(scenario, camera))
        view = detect_objects(images[camera], model, poses[camera], knowledge)
        marked = marked_image(images[camera], assign_ids(known, view), model, poses[camera], knowledge)
        known = merged_objects(known, view)
        written.append(out_dir / f"{camera}_detections.png")
        write_png(written[-1], marked)
    return written


def marked_image(rgb: np.ndarray, labelled: list[tuple[Detection, str]], camera: CameraModel, X_WC,
                 knowledge: Knowledge) -> np.ndarray:
    """A copy of the image with each detection's corners marked where its top face is, and its id and class."""
    marked = np.array(rgb, copy=True)
    tubes = [d.box for d, _ in labelled if d.kind == "tube"]
    for index, (detection, object_id) in enumerate(labelled):
        z = _top_height(detection, tubes, knowledge)
        _dots(marked, detection.box.corners(), z, camera, X_WC, 5, (MIN_CORNER, OTHER_CORNER, MAX_CORNER))
        lines = [f"{object_id} ({detection.kind})"]
        if detection.parts is not None:
            for box in (detection.parts.handle, *(h.box for h in detection.parts.hooks)):
                _dots(marked, box.corners(), z, camera, X_WC, 2, (PART_CORNER,) * 3)
            lines += [f"hook {h.end}-{h.side}" for h in detection.parts.hooks] or ["stick"]
        if detection.free_space is not None:
            _dots(marked, detection.free_space.corners(), knowledge.tube_floor_z, camera, X_WC, 3,
                  (FREE_SPACE_CORNER,) * 3)
        # The label goes above or below the box, every other one below, so that neighbours' labels do not meet.
        corners = plane_to_pixels([[detection.box.x_min, detection.box.y_min], [detection.box.x_max,
                                                                                detection.box.y_max]], z, camera, X_WC)
        left, top, bottom = corners[:, 0].min(), corners[:, 1].min(), corners[:, 1].max()
        below = index % 2 == 1
        for k, line in enumerate(lines):
            y = bottom + 14 + 12 * k if below else top - 8 - 12 * (len(lines) - 1 - k)
            _text(marked, line, (int(left), int(y)))
    return marked


def _top_height(detection: Detection, tubes, knowledge: Knowledge) -> float:
    if detection.kind == "tool":
        return knowledge.table_z + knowledge.tool_thickness
    if detection.kind == "tube":
        return knowledge.tube_top_z
    x, y = detection.box.center
    inside = any(t.x_min < x < t.x_max and t.y_min < y < t.y_max for t in tubes)
    return (knowledge.tube_floor_z if inside else knowledge.table_z) + knowledge.cube_size


def _dots(image, corners, z, camera, X_WC, radius: int, colours) -> None:
    """Dots at a box's corners: the min corner, the two others, the max corner."""
    x_min, y_min, x_max, y_max = corners
    points = plane_to_pixels([[x_min, y_min], [x_min, y_max], [x_max, y_min], [x_max, y_max]], z, camera, X_WC)
    for (u, v), colour in zip(points, (colours[0], colours[1], colours[1], colours[2]), strict=True):
        cv2.circle(image, (int(round(u)), int(round(v))), radius, colour, thickness=-1, lineType=cv2.LINE_AA)


def _text(image, text: str, origin) -> None:
    height, width = image.shape[:2]
    (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.35, 1)
    x = int(np.clip(origin[0], 2, width - w - 2))
    y = int(np.clip(origin[1], h + 2, height - 2))
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (255, 255, 255), 1, cv2.LINE_AA)
