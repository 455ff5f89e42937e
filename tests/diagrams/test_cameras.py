"""Both cameras render the scene: the cube, the tube and every tool appear where the plant says they are."""

import dataclasses

import numpy as np
from pydrake.math import RigidTransform

from diagrams.station import MakeStation
from diagrams.system_config import camera_model, global_camera_pose, wrist_camera_model
from systems.baxter_names import WRIST_CAMERA_FRAME

from support.stations import default_scenario, gripper_goals


def pixel_of(p_W, X_WC, config):
    camera = camera_model(config)
    p_C = X_WC.inverse() @ np.asarray(p_W)
    cx, cy = camera.cx, camera.cy
    assert p_C[2] > 0, "behind the camera"
    return int(round(camera.fx * p_C[0] / p_C[2] + cx)), int(round(camera.fy * p_C[1] / p_C[2] + cy))


def looks_like(rgb, color) -> bool:
    """Same hue as the object's colour: lighting scales the colour, it does not turn it."""
    a, b = np.asarray(rgb, float), np.asarray(color[:3], float)
    return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b) + 1e-9)) > 0.97 and a.max() > 20


def object_points(scenario, plant, context):
    """Ground truth from the plant: a point on the top face of each object, with its colour."""
    top = scenario.table.top_z
    tube, cube = scenario.tube, scenario.cube
    X_WCube = plant.GetBodyByName("cube").EvalPoseInWorld(context)
    X_WTube = plant.GetBodyByName("tube").EvalPoseInWorld(context)
    wall_top = tube.floor_thickness + tube.wall_height
    points = {
        "cube": (X_WCube @ np.array([0, 0, cube.size / 2]), cube.color),
        "tube": (X_WTube @ np.array([tube.inner_length / 2, tube.inner_width / 2 + tube.wall_thickness / 2,
                                     wall_top]), tube.wall_color),
    }
    for tool in scenario.tools:
        X_WTool = plant.GetBodyByName(tool.name).EvalPoseInWorld(context)
        thickness = scenario.shapes[tool.name].thickness
        points[tool.name] = (X_WTool @ np.array([0, 0, thickness]), tool.color)
    assert all(p[2] > top for p, _ in points.values())
    return points


def test_global_camera_sees_every_object_where_it_is():
    scenario = default_scenario()
    station = MakeStation(scenario)
    context = station.CreateDefaultContext()
    plant = station.GetSubsystemByName("plant")
    image = station.GetOutputPort("global_camera.rgb_image").Eval(context)
    camera = scenario.global_camera
    assert (image.width(), image.height()) == (camera.width, camera.height)
    X_WC = global_camera_pose(camera)
    for name, (p_W, color) in object_points(scenario, plant, plant.GetMyContextFromRoot(context)).items():
        u, v = pixel_of(p_W, X_WC, camera)
        assert 0 <= u < camera.width and 0 <= v < camera.height, f"{name} is outside the image"
        assert looks_like(image.data[v, u, :3], color), f"{name}: pixel {image.data[v, u, :3]} at ({u}, {v})"


def test_wrist_camera_sees_the_cube_from_above_the_tube():
    base = default_scenario()
    cube_x = base.tube.mouth_x + base.cube.depth + base.cube.size / 2
    (q_over,) = gripper_goals(base, [0.30], cube_x - 0.03, base.tube.center_y)
    scenario = default_scenario(right_arm_posture=list(q_over))
    station = MakeStation(scenario)
    context = station.CreateDefaultContext()
    plant = station.GetSubsystemByName("plant")
    plant_context = plant.GetMyContextFromRoot(context)
    image = station.GetOutputPort("wrist_camera.rgb_image").Eval(context)
    X_WC = plant.GetFrameByName(WRIST_CAMERA_FRAME).CalcPoseInWorld(plant_context)
    points = object_points(scenario, plant, plant_context)
    for name in ("cube", "tube"):
        p_W, color = points[name]
        u, v = pixel_of(p_W, X_WC, scenario.wrist_camera)
        assert 0 <= u < image.width() and 0 <= v < image.height(), f"{name} is outside the wrist image"
        assert looks_like(image.data[v, u, :3], color), f"{name}: pixel {image.data[v, u, :3]} at ({u}, {v})"


def test_half_the_light_gives_a_darker_image():
    scenario = default_scenario()
    dim = default_scenario(light=dataclasses.replace(scenario.light, intensity=0.5))
    mean = []
    for s in (scenario, dim):
        station = MakeStation(s)
        image = station.GetOutputPort("global_camera.rgb_image").Eval(station.CreateDefaultContext())
        mean.append(float(image.data[:, :, :3].mean()))
    assert mean[1] < 0.7 * mean[0]


def test_camera_pose_is_the_scenarios():
    camera = default_scenario().global_camera
    X_WC = global_camera_pose(camera)
    assert isinstance(X_WC, RigidTransform)
    np.testing.assert_allclose(X_WC.translation(), camera.X_PB.translation)
    # Looking straight down.
    np.testing.assert_allclose(X_WC.rotation().matrix()[:, 2], [0, 0, -1], atol=1e-12)


def test_the_wrist_camera_model_knows_the_rows_its_gripper_hides():
    """The gripper is what stays dark in the wrist image wherever the hand hovers (the scene's dark shadows move
    with it): exactly the first hidden_top rows, the model's, from the gripper's boxes."""
    base = default_scenario()
    dark = []
    for x, y, yaw in [(0.45, -0.75, 0.0), (0.55, -0.45, 0.6), (0.62, -0.05, -0.4)]:
        (q,) = gripper_goals(base, [0.25], x, y, yaw=yaw)
        station = MakeStation(default_scenario(right_arm_posture=list(q)))
        rgb = np.asarray(station.GetOutputPort("wrist_camera.rgb_image").Eval(station.CreateDefaultContext()).data)
        dark.append(rgb[..., :3].max(axis=2) < 40)
    gripper_rows = np.nonzero(np.logical_and.reduce(dark).any(axis=1))[0]
    hidden = wrist_camera_model(base.wrist_camera).hidden_top
    assert hidden > 0 and camera_model(base.wrist_camera).hidden_top == 0
    assert gripper_rows.min() == 0 and gripper_rows.max() + 1 == hidden
