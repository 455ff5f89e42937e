"""Writes what the cameras see at one moment of a simulation: the raw images as PNG files and, given the
scenario, the same images with every detected object marked as in the paper's Fig. 4
(diagrams/experiments/overlay.py), and the record they make, `detections.json`."""

import json
import math
from pathlib import Path

from diagrams.experiments.overlay import marked_image, rgb_of, write_png
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.baxter_names import WRIST_CAMERA_FRAME
from systems.messages import DetectedObject
from systems.perception.detection import detect_objects
from systems.perception.record import assign_ids, merged_objects

CAMERAS = ("wrist_camera", "global_camera")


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
