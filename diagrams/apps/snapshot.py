"""Writes what the cameras see at one moment of a simulation: the raw images as PNG files and, given the
scenario, the same images with every detected object marked as in the paper's Fig. 4 (a dot at each corner of its
footprint's rectangle, the corner at the min of its own frame larger, the corners of its handle and hooks, its id
and class beside it), and the record they make, `detections.json`."""

import json
import math
from pathlib import Path

import cv2
import numpy as np

from diagrams.station import camera_model, global_camera_pose, scene_knowledge
from systems.baxter_names import WRIST_CAMERA_FRAME
from systems.messages import DetectedObject, box_corners
from systems.perception.camera import CameraModel, plane_to_pixels
from systems.perception.detection import detect_objects
from systems.perception.record import assign_ids, merged_objects
from systems.perception.shapes import Knowledge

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
    scenario also <camera>_detections.png, the image with the objects perception finds in it, and
    detections.json, the record of both looks (the global camera's first: its ids name what the wrist camera sees
    too) and the ids each camera saw."""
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
    known, seen = (), {}
    for camera in ("global_camera", "wrist_camera"):
        model = camera_model(getattr(scenario, camera))
        view = detect_objects(images[camera], model, poses[camera], knowledge,
                              with_unknown=camera == "global_camera")
        ids = [object_id for _, object_id in assign_ids(known, view)]
        known = merged_objects(known, view)
        by_id = {o.id: o for o in known}
        shown = [by_id[object_id] for object_id in ids if object_id in by_id]
        seen[camera] = [o.id for o in shown]
        written.append(out_dir / f"{camera}_detections.png")
        write_png(written[-1], marked_image(images[camera], shown, model, poses[camera], knowledge))
    written.append(out_dir / "detections.json")
    written[-1].write_text(json.dumps({"objects": [object_json(o) for o in known], "seen_by": seen}, indent=1) + "\n")
    return written


def object_json(o: DetectedObject) -> dict:
    """An object of the record as JSON: its id and kind, its centre (of its footprint's rectangle) and its frame
    in W (yaw in degrees), its rectangle in its own frame and its corners in W, and its parts in its own frame."""
    def box(b):
        return None if b is None else [b.x_min, b.y_min, b.x_max, b.y_max]

    center = o.pose.apply(o.extent.center)
    found = {"id": o.id, "kind": o.kind, "center": [float(center[0]), float(center[1])],
             "pose": {"x": o.pose.x, "y": o.pose.y, "yaw_deg": math.degrees(o.pose.yaw)},
             "extent": box(o.extent), "corners": o.corners().tolist()}
    if o.kind == "tool":
        found["handle"] = box(o.handle)
        found["hooks"] = [{"side": h.side, "end": h.end, "at": o.hook_at(h), "box": box(h.box)} for h in o.hooks]
    if o.free_space is not None:
        found["free_space"] = box(o.free_space)
    if o.outline:
        found["outline"] = [list(p) for p in o.outline]
    return found


def marked_image(rgb: np.ndarray, objects: list[DetectedObject], camera: CameraModel, X_WC,
                 knowledge: Knowledge) -> np.ndarray:
    """A copy of the image with each object's corners marked where its top face is, and its id and class."""
    marked = np.array(rgb, copy=True)
    tubes = [o for o in objects if o.kind == "tube"]
    for index, o in enumerate(objects):
        z = _top_height(o, tubes, knowledge)
        _dots(marked, o.corners(), z, camera, X_WC, 5, (MIN_CORNER, OTHER_CORNER, MAX_CORNER, OTHER_CORNER))
        lines = [f"{o.id} ({o.kind})"]
        if o.kind == "tool":
            for part in (o.handle, *(h.box for h in o.hooks)):
                _dots(marked, o.pose.apply(box_corners(part)), z, camera, X_WC, 2, (PART_CORNER,) * 4)
            lines += [f"hook {h.end}-{h.side} at {100 * o.hook_at(h):.1f} cm" for h in o.hooks] or ["stick"]
        if o.free_space is not None:
            _dots(marked, o.pose.apply(box_corners(o.free_space)), knowledge.tube_floor_z, camera, X_WC, 3,
                  (FREE_SPACE_CORNER,) * 4)
        # The label goes above or below the object, every other one below, so that neighbours' labels do not meet.
        corners = plane_to_pixels(o.corners(), z, camera, X_WC)
        left, top, bottom = corners[:, 0].min(), corners[:, 1].min(), corners[:, 1].max()
        below = index % 2 == 1
        for k, line in enumerate(lines):
            y = bottom + 14 + 12 * k if below else top - 8 - 12 * (len(lines) - 1 - k)
            _text(marked, line, (int(left), int(y)))
    return marked


def _top_height(o: DetectedObject, tubes, knowledge: Knowledge) -> float:
    if o.kind in ("tool", "unknown"):
        return knowledge.table_z + knowledge.tool_thickness
    if o.kind == "tube":
        return knowledge.tube_top_z
    inside = any(_inside(t, o.pose.x, o.pose.y) for t in tubes)
    return (knowledge.tube_floor_z if inside else knowledge.table_z) + knowledge.cube_size


def _inside(tube: DetectedObject, x: float, y: float) -> bool:
    u, v = tube.pose.inverse().apply((x, y))
    return tube.extent.x_min < u < tube.extent.x_max and tube.extent.y_min < v < tube.extent.y_max


def _dots(image, corners, z, camera, X_WC, radius: int, colours) -> None:
    """Dots at the corners of a box (counter-clockwise from the min corner of its own frame)."""
    for (u, v), colour in zip(plane_to_pixels(corners, z, camera, X_WC), colours, strict=True):
        cv2.circle(image, (int(round(u)), int(round(v))), radius, colour, thickness=-1, lineType=cv2.LINE_AA)


def _text(image, text: str, origin) -> None:
    height, width = image.shape[:2]
    (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.35, 1)
    x = int(np.clip(origin[0], 2, width - w - 2))
    y = int(np.clip(origin[1], h + 2, height - 2))
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (255, 255, 255), 1, cv2.LINE_AA)
