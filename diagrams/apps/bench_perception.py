"""Speed of perception, per camera: milliseconds per frame for detection alone and for rendering plus detection.
Figures are measured and reported, never asserted."""

import time

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from diagrams.scenario import Scenario
from diagrams.station import MakeStation
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.arm_kinematics import R_WG_DOWN, right_arm_indices, solve_gripper_pose
from systems.baxter_names import GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.perception.camera import CameraModel, checked_pixels
from systems.perception.contours import pixels_of
from systems.perception.detection import detect_objects
from systems.perception.held_tool import gripper_frame, handle_bands, held_handle, held_top_z
from systems.perception.shapes import Knowledge

WRIST_HEIGHT = 0.30  # the hand over the first tool, this high above the table, as when looking for it


def bench_perception(scenario: Scenario, frames: int = 20) -> dict:
    """For each camera: the median milliseconds per frame of the detector's work on one image (detect_objects,
    and for the wrist camera also the search for a held handle) with the image already rendered, of rendering
    alone, and of rendering plus detection; and how many objects the camera saw. The global camera looks at the
    scene with the arm at home; the wrist camera looks down from WRIST_HEIGHT over the first tool, the hand
    turned so that the tool's length runs across the image (the home posture shows it nothing)."""
    station = MakeStation(scenario)
    context = station.CreateDefaultContext()
    plant = station.GetSubsystemByName("plant")
    plant_context = plant.GetMyMutableContextFromRoot(context)
    knowledge = scene_knowledge(scenario)
    figures = {"global_camera": _bench_camera(station, context, "global_camera", camera_model(scenario.global_camera),
                                              global_camera_pose(scenario.global_camera), knowledge, None, frames)}
    if scenario.tools:
        tool = scenario.tools[0]
        q = plant.GetPositions(plant_context)
        X_WG = RigidTransform(RotationMatrix.MakeZRotation(np.pi / 2) @ R_WG_DOWN,
                              [tool.x, tool.y, scenario.table.top_z + WRIST_HEIGHT])
        result = solve_gripper_pose(plant, q, X_WG)
        if result.success:
            q[right_arm_indices(plant)] = result.q
            plant.SetPositions(plant_context, q)
    X_WC = plant.GetFrameByName(WRIST_CAMERA_FRAME).CalcPoseInWorld(plant_context)
    X_WG = plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(plant_context)
    figures["wrist_camera"] = _bench_camera(station, context, "wrist_camera", camera_model(scenario.wrist_camera),
                                            X_WC, knowledge, X_WG, frames)
    return figures


def _bench_camera(station, context, camera: str, model: CameraModel, X_WC, knowledge: Knowledge, X_WG, frames: int):
    plant = station.GetSubsystemByName("plant")
    plant_context = plant.GetMyMutableContextFromRoot(context)
    port = station.GetOutputPort(f"{camera}.rgb_image")
    cube = plant.GetBodyByName("cube")
    X_WCube = cube.EvalPoseInWorld(plant_context)

    def look(rgb):
        seen = pixels_of(rgb)  # as a look of the wrist camera has them: edges found once for both searches
        view = detect_objects(seen, model, X_WC, knowledge, with_unknown=X_WG is None)
        if X_WG is not None:
            top = held_top_z(X_WG.translation(), knowledge)
            held_handle(handle_bands(seen, model, X_WC, knowledge, top), gripper_frame(X_WG))
        return view

    def render(k: int):
        # A change of the plant's state makes the camera render anew: the cube moves by a hair.
        plant.SetFreeBodyPose(plant_context, cube, RigidTransform(
            X_WCube.rotation(), X_WCube.translation() + [0.0, (k % 2) * 1e-5, 0.0]))
        return checked_pixels(port.Eval(context), model, f"{camera}.rgb_image")

    rgb = render(0)
    view = look(rgb)
    detect, rendering, both = [], [], []
    for k in range(frames):
        start = time.perf_counter()
        look(rgb)
        detect.append(time.perf_counter() - start)
        start = time.perf_counter()
        image = render(k + 1)
        rendering.append(time.perf_counter() - start)
        look(image)
        both.append(time.perf_counter() - start)
    return {"frames": frames, "objects_seen": len(view.detections), "detect_ms": 1000 * float(np.median(detect)),
            "render_ms": 1000 * float(np.median(rendering)), "render_and_detect_ms": 1000 * float(np.median(both))}
