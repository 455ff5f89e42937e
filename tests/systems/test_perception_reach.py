"""Perception of the reach task's scene from the global camera's pixels: the zone drawn on the table, the wall and
the cube against it, the tools, each with its pose and extent, against the plant's ground truth; over seeded random
reach layouts (randomize.py: the zone turned, the wall on either side), every object found and classified right and
the corners of every rectangle within the bounds below. One station per layout (the zone is welded to the table),
rendered: no simulation."""

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from diagrams.experiments.randomize import randomized_scenario
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import zone_pose
from diagrams.station import MakeStation
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.messages import PrimitiveStates, wrap_angle
from systems.perception.camera import checked_pixels
from systems.perception.detection import View, detect_objects
from systems.perception.record import world_record

from support.rig import Rig

REACH = MODELS_DIR / "scenarios" / "reach.yaml"
KINDS = ("zone", "wall", "cube")
MEDIAN_CORNER_ERROR, MAX_CORNER_ERROR = 0.001, 0.003  # the zone, the wall and the cube
TOOL_MEDIAN_CORNER_ERROR, TOOL_MAX_CORNER_ERROR = 0.002, 0.005  # as test_perception_accuracy's
MAX_YAW_ERROR = math.radians(1.5)


def first_look(layout) -> PrimitiveStates:
    station = MakeStation(layout)
    image = station.GetOutputPort("global_camera.rgb_image").Eval(station.CreateDefaultContext())
    camera = camera_model(layout.global_camera)
    view = detect_objects(checked_pixels(image, camera, "global_camera.rgb_image"), camera,
                          global_camera_pose(layout.global_camera), scene_knowledge(layout))
    return world_record(PrimitiveStates(valid=False, reason="first look"), view, 0.0, required=KINDS), station


def nearest_corner_errors(detected, truth) -> list[float]:
    """A rectangle's corners, each matched with the nearest of the truth's (its frame is a half or quarter turn's
    choice)."""
    d, t = detected.corners(), truth.corners()
    return [float(np.min(np.linalg.norm(t - p, axis=1))) for p in d]


def compare(record, truth, figures) -> list[str]:
    """What is wrong with a record; its corner errors (m) and yaw errors (rad, modulo the rectangle's symmetry) go
    into `figures`, by kind."""
    if not record.valid:
        return [f"invalid: {record.reason}"]
    kinds = [o.kind for o in record.objects]
    problems = []
    if sorted(kinds) != sorted([*KINDS, *["tool"] * len(truth["tools"])]):
        problems.append(f"found {kinds}, expected a zone, a wall, a cube and {len(truth['tools'])} tools")
    for kind in KINDS:
        if kind in kinds:
            found, expected = record.by_id(kind), truth[kind]
            figures["corner"][kind] += nearest_corner_errors(found, expected)
            turn = math.pi / 2 if kind == "cube" else math.pi
            figures["yaw"][kind].append(abs(wrap_angle(math.pi / turn * (found.pose.yaw - expected.pose.yaw)))
                                        * turn / math.pi)
    for name, expected in truth["tools"].items():
        center = expected.pose.apply(expected.extent.center)
        found = [o for o in record.of_kind("tool") if np.linalg.norm(o.pose.apply(o.extent.center) - center) < 0.03]
        if len(found) != 1:
            problems.append(f"{name}: {len(found)} detections near its centre {center.round(3).tolist()}")
            continue
        figures["corner"]["tool"] += nearest_corner_errors(found[0], expected)
    return problems


def table(figures) -> str:
    rows = []
    for kind, errors in figures["corner"].items():
        mm = 1000 * np.array(errors)
        line = f"{kind:6s} {len(mm):4d} corners: median {np.median(mm):.2f} mm, max {mm.max():.2f} mm"
        if figures["yaw"].get(kind):
            degrees = np.degrees(figures["yaw"][kind])
            line += f"; yaw median {np.median(degrees):.3f}, max {degrees.max():.2f} degrees"
        rows.append(line)
    return "\n".join(rows)


def accuracy(seeds, perception_ground_truth):
    scenario = LoadScenario(REACH)
    figures = {"corner": {k: [] for k in (*KINDS, "tool")}, "yaw": {k: [] for k in KINDS}}
    problems = []
    for seed in seeds:
        layout = randomized_scenario(scenario, seed)
        record, station = first_look(layout)
        plant = station.GetSubsystemByName("plant")
        truth = perception_ground_truth(layout, plant, plant.CreateDefaultContext())
        problems += [f"seed {seed}: {p}" for p in compare(record, truth, figures)]
    summary = f"{len(seeds)} random reach layouts:\n" + table(figures)
    print(summary)
    assert not problems, "\n".join(problems)
    scene = np.concatenate([figures["corner"][kind] for kind in KINDS])
    assert np.median(scene) <= MEDIAN_CORNER_ERROR and scene.max() <= MAX_CORNER_ERROR, summary
    tools = np.array(figures["corner"]["tool"])
    assert np.median(tools) <= TOOL_MEDIAN_CORNER_ERROR and tools.max() <= TOOL_MAX_CORNER_ERROR, summary
    assert max(max(errors) for errors in figures["yaw"].values()) <= MAX_YAW_ERROR, summary
    return summary


def test_the_global_camera_sees_the_zone_the_wall_the_cube_and_the_tools_of_random_reach_layouts(
        perception_ground_truth, record_property):
    record_property("accuracy", accuracy(range(6), perception_ground_truth))


@pytest.mark.slow
def test_the_global_camera_sees_the_reach_scene_right_over_60_random_layouts(perception_ground_truth,
                                                                            record_property):
    record_property("accuracy", accuracy(range(100, 160), perception_ground_truth))


def test_the_detector_names_the_reach_scene_and_trusts_a_first_look_only_with_its_zone_wall_and_cube():
    record = Rig(LoadScenario(REACH)).look()
    assert record.valid, record.reason
    assert [o.id for o in record.objects[:3]] == ["cube", "wall", "zone"]
    assert [o.id for o in record.of_kind("tool")] == [f"tool_{k}" for k in range(1, 6)]
    empty = world_record(PrimitiveStates(valid=False, reason="first look"), View((), 128.0), 0.0, required=KINDS)
    assert not empty.valid and empty.reason == "no zone and no wall and no cube found in the global camera's image"


def test_the_cube_pulled_onto_the_zone_or_across_its_edge_is_found_and_the_zone_stays():
    scenario = LoadScenario(REACH)
    rig = Rig(scenario)
    first = rig.look()
    X_WZone = zone_pose(scenario.zone)
    for along in (0.0, scenario.zone.length / 2, 0.10):  # on the zone, its centre on the far edge, beyond
        p_WCube = X_WZone.apply((along, 0.0))
        rig.move_body("cube", RigidTransform(RotationMatrix.MakeZRotation(X_WZone.yaw),
                                             [*p_WCube, scenario.table.top_z + scenario.cube.size / 2]))
        record = rig.look()
        cube = record.by_id("cube")
        assert np.linalg.norm(cube.pose.apply(cube.extent.center) - p_WCube) < 0.002, along
        assert record.by_id("zone").corners() == pytest.approx(first.by_id("zone").corners(), abs=0.002)
        assert record.by_id("wall").corners() == pytest.approx(first.by_id("wall").corners(), abs=0.002)
