"""Writes what the cameras see at one moment of a simulation, as PNG files: the raw images and, given the
scenario, the same images with every detected object marked as in the paper's Fig. 4
(diagrams/experiments/overlay.py)."""

from pathlib import Path

from diagrams.experiments.overlay import marked_image, rgb_of, write_png
from diagrams.station import camera_model, global_camera_pose, scene_knowledge
from systems.baxter_names import WRIST_CAMERA_FRAME
from systems.perception import assign_ids, detect_objects, merged_objects, to_object

CAMERAS = ("wrist_camera", "global_camera")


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
        seen = [to_object(detection, object_id) for detection, object_id in assign_ids(known, view)]
        known = merged_objects(known, view)
        written.append(out_dir / f"{camera}_detections.png")
        write_png(written[-1], marked_image(images[camera], seen, model, poses[camera], knowledge))
    return written
