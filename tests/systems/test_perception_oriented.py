"""Perception beyond the axis-aligned scene: turned shapes drawn here, tools lying at the table's edge, unknown shapes,
the tool's frame of its own shape (docs/conventions.md, "Tool frame") in one look and from one look to the next as
the tool is turned, handles seen by the wrist camera at any yaw, the held tool tracked with its yaw as the gripper
turns it, and when the wrist camera is looked through."""

import math

import cv2
import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from diagrams.experiments.reach import tool_object
from diagrams.scenario import MODELS_DIR, ToolPlacement
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import tool_parts
from diagrams.system_config import camera_model, scene_knowledge
from systems.arm_kinematics import R_WG_DOWN
from systems.baxter_names import FINGERTIP_OVERLAP, GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.messages import Box2, DetectedObject, Pose2, PrimitiveStates, wrap_angle
from systems.perception.camera import CameraModel, checked_pixels, plane_to_pixels
from systems.perception.detection import View, detect_objects
from systems.perception.held_tool import Grasp, handle_bands
from systems.perception.object_detector import WRIST_LOOK_PERIOD, wrist_look_needed
from systems.perception.record import merged_objects, world_record
from systems.perception.shapes import Detection, Knowledge
from systems.tool_geometry import grasp_height, grasp_pose

from support.records import tool
from support.rig import Rig

DEFAULT_SCENARIO = MODELS_DIR / "scenarios" / "default.yaml"


def default_scenario(**overrides):
    return LoadScenario(DEFAULT_SCENARIO, overrides)


def corner_distance(detected, truth) -> float:
    """The largest distance between matching corners of two objects' rectangles (in W)."""
    return float(np.max(np.linalg.norm(detected.corners() - truth.corners(), axis=1)))


def yaw_error(a: float, b: float) -> float:
    return abs(wrap_angle(a - b))


# ----------------------------------------------------------------------------------------------------------------
# Shapes drawn with cv2, seen by a camera 1 m above the plane z = 0 looking straight down (1 pixel is 1 mm).

CAMERA = CameraModel(600, 500, 1000.0, 1000.0, 299.5, 249.5)
X_WC_DOWN = RigidTransform(RollPitchYaw(np.radians([180.0, 0.0, -90.0])), [0.0, 0.0, 1.0])
FLAT = Knowledge(table_z=0.0, tube_floor_z=0.0, tube_top_z=0.06, cube_size=0.05, tool_thickness=0.0,
                 tube_size=(0.262, 0.144))
TABLE, GREEN = (205, 190, 160), (40, 110, 60)
DRAWN_TOLERANCE = 0.0025  # two and a half pixels: the edges of shapes drawn turned, anti-aliased


def drawing(polygons_W) -> np.ndarray:
    """An image of polygons of the plane z = 0 (each N x 2, metres in W), filled."""
    rgb = np.full((CAMERA.height, CAMERA.width, 3), TABLE, np.uint8)
    for polygon in polygons_W:
        pixels = plane_to_pixels(np.asarray(polygon), 0.0, CAMERA, X_WC_DOWN) - 0.5  # pixel centres
        cv2.fillPoly(rgb, [np.round(pixels * 16).astype(np.int32)], GREEN, lineType=cv2.LINE_AA, shift=4)
    return rgb


def tool_polygons(shape_parts, pose: Pose2):
    return [pose.apply([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]) for _, (x0, y0, x1, y1) in shape_parts]


class Shape:
    """A tool shape given by its parts, as the scenario's are (scene_geometry.tool_parts)."""

    def __init__(self, length, width, hooks=()):
        self.handle_length, self.handle_width, self.hooks = length, width, list(hooks)


class HookSpec:
    def __init__(self, length, width, at, side):
        self.length, self.width, self.at, self.end, self.side = length, width, at, None, side


@pytest.mark.parametrize("yaw_deg", [0.0, 17.0, 30.0, 45.0, 90.0, 123.0, -62.0, 180.0])
@pytest.mark.parametrize("name, shape, hooks_name_an_end", [
    ("L", Shape(0.30, 0.02, [HookSpec(0.05, 0.025, 0.0125, "left")]), True),
    ("F", Shape(0.30, 0.02, [HookSpec(0.07, 0.02, 0.01, "left"), HookSpec(0.045, 0.02, 0.11, "left")]), True),
    ("rake", Shape(0.28, 0.02, [HookSpec(0.04, 0.015, 0.03, "both"), HookSpec(0.04, 0.015, 0.13, "both")]), True),
    ("long middle hook", Shape(0.30, 0.02, [HookSpec(0.14, 0.02, 0.15, "right")]), False),
])
def test_a_turned_tool_is_found_with_its_frame_hooks_and_boxes(name, shape, hooks_name_an_end, yaw_deg):
    pose = Pose2(0.01, -0.02, math.radians(yaw_deg))
    (detection,) = detect_objects(drawing(tool_polygons(tool_parts(shape), pose)), CAMERA, X_WC_DOWN,
                                  FLAT).detections
    assert detection.kind == "tool"
    seen = detection.to_object("tool_1")
    truth = tool_object("tool_1", shape, pose)
    if hooks_name_an_end:
        # Its hooks are nearer the drawn shape's +x end: its frame is the shape's at any yaw.
        assert yaw_error(seen.pose.yaw, pose.yaw) < math.radians(0.5)
    else:
        # Balanced: in a first look, its back end is the end away from the robot, yaw in (-90, 90] degrees.
        assert -math.pi / 2 < seen.pose.yaw <= math.pi / 2 + 1e-9
    assert yaw_error(seen.pose.yaw, truth.pose.yaw) < math.radians(0.5)
    assert sorted((h.side, h.end) for h in seen.hooks) == sorted((h.side, h.end) for h in truth.hooks)
    for detected, expected in zip(sorted(seen.hooks, key=lambda h: (h.side, -h.box.x_max)),
                                  sorted(truth.hooks, key=lambda h: (h.side, -h.box.x_max)), strict=True):
        assert abs(seen.hook_at(detected) - truth.hook_at(expected)) < DRAWN_TOLERANCE
    assert corner_distance(seen, truth) < DRAWN_TOLERANCE


@pytest.mark.parametrize("polygon, kind", [
    ([[-0.05, -0.06], [0.07, -0.06], [0.0, 0.08]], "a triangle"),
    ([[0.05 * math.cos(a), 0.05 * math.sin(a)] for a in np.linspace(0, 2 * math.pi, 64, endpoint=False)], "a disc"),
    ([[-0.06, -0.06], [0.06, -0.06], [0.06, 0.06], [-0.06, 0.06]], "a square slab"),
    ([[-0.15, -0.01], [0.15, -0.01], [0.15, 0.01], [0.08, 0.01], [0.03, 0.06], [0.0, 0.06], [0.05, 0.01],
      [-0.15, 0.01]], "a handle with a slanted hook"),
])
def test_a_shape_that_is_no_tool_cube_or_tube_is_unknown_with_its_footprint(polygon, kind):
    turned = Pose2(0.02, 0.01, math.radians(25.0)).apply(np.array(polygon))
    view = detect_objects(drawing([turned]), CAMERA, X_WC_DOWN, FLAT)
    (unknown,) = view.detections
    assert unknown.kind == "unknown", kind
    # Its footprint's polygon, and around it its minimum-area rectangle.
    outline = np.array(unknown.outline)
    assert cv2.contourArea(outline.astype(np.float32)) == pytest.approx(cv2.contourArea(turned.astype(np.float32)),
                                                                       rel=0.08)
    _, sides, _ = cv2.minAreaRect(turned.astype(np.float32))
    assert unknown.extent.width_x * unknown.extent.width_y == pytest.approx(sides[0] * sides[1], rel=0.08)
    inside = unknown.pose.inverse().apply(turned)
    assert np.all(np.abs(inside) <= [unknown.extent.x_max + 0.003, unknown.extent.y_max + 0.003])
    # Never forced into a class, and left out where only known objects are wanted.
    assert not detect_objects(drawing([turned]), CAMERA, X_WC_DOWN, FLAT, with_unknown=False).detections


def test_a_fixture_seen_far_from_where_it_was_is_something_else_and_the_cube_may_move_anywhere():
    """The arm over the reach task's wall hides it and its white gripper is seen as a strip of the wall's size, 0.2 m
    away: the wall stays where it was. The cube, dragged, is taken where it is seen; the wall nudged a little too."""
    strip = Box2(-0.04, -0.015, 0.04, 0.015)
    wall = DetectedObject("wall", "wall", Pose2(0.88, 0.0, 0.26), strip)
    cube = DetectedObject("cube", "cube", Pose2(0.90, -0.04, 0.26), Box2(-0.025, -0.025, 0.025, 0.025))
    record = (cube, wall)
    gripper = Detection("wall", Pose2(0.70, -0.19, 0.26), strip)
    dragged = Detection("cube", Pose2(0.70, -0.09, 0.26), cube.extent)
    merged = {o.id: o for o in merged_objects(record, View((gripper, dragged), 120.0))}
    assert merged["wall"].pose == wall.pose and merged["cube"].pose == dragged.pose
    nudged = Detection("wall", Pose2(0.89, 0.005, 0.26), strip)
    assert {o.id: o for o in merged_objects(record, View((nudged,), 120.0))}["wall"].pose == nudged.pose


def test_an_unknown_shape_keeps_its_id_and_one_that_covers_a_known_object_is_that_object():
    square = np.array([[-0.06, -0.06], [0.06, -0.06], [0.06, 0.06], [-0.06, 0.06]])
    first = detect_objects(drawing([square]), CAMERA, X_WC_DOWN, FLAT)
    record = merged_objects((), first)
    assert [o.id for o in record] == ["unknown_1"]
    moved = detect_objects(drawing([square + (0.01, 0.0)]), CAMERA, X_WC_DOWN, FLAT)
    assert [o.id for o in merged_objects(record, moved)] == ["unknown_1"]
    # A tool of the record where the shape is: a tool in the tube, or pushed against another, joins their
    # silhouettes; the shape is not a new object.
    tool = DetectedObject("tool", "tool_1", Pose2(0.0, 0.0, 0.0), first.detections[0].extent,
                          handle=first.detections[0].extent)
    assert [o.id for o in merged_objects((tool,), first)] == ["tool_1"]


def drawn_looks(shape, yaws_deg):
    """The records after looks at one drawn tool, turned to each yaw in turn (its handle's centre still)."""
    records = []
    for yaw_deg in yaws_deg:
        pose = Pose2(0.0, 0.0, math.radians(yaw_deg))
        view = detect_objects(drawing(tool_polygons(tool_parts(shape), pose)), CAMERA, X_WC_DOWN, FLAT)
        records.append(merged_objects(records[-1] if records else (), view))
    return records


def test_a_tool_whose_hooks_name_its_back_end_is_seen_so_in_every_look_however_it_was_turned():
    shape = Shape(0.30, 0.02, [HookSpec(0.05, 0.025, 0.0125, "left")])
    yaws_deg = (30.0, 150.0, -90.4, 89.6, -170.0, 10.0)  # turned by 60 to 180 degrees between looks
    for yaw_deg, (seen,) in zip(yaws_deg, drawn_looks(shape, yaws_deg), strict=True):
        assert seen.id == "tool_1"
        assert yaw_error(seen.pose.yaw, math.radians(yaw_deg)) < math.radians(0.5), yaw_deg
        assert [(h.end, h.side) for h in seen.hooks] == [("back", "left")], yaw_deg


def test_a_tool_whose_hooks_name_no_end_keeps_the_back_end_its_last_estimate_had():
    middle_hook = Shape(0.30, 0.02, [HookSpec(0.05, 0.025, 0.15, "left")])
    # Turned by less than a quarter between looks, past W's y and round: first seen at 60 degrees; at 90.4 and
    # past it a first look would turn its frame round (to -89.6, -30, ...), its last estimate does not.
    yaws_deg = (60.0, 89.6, 90.4, 150.0, -150.0, -100.0)
    for yaw_deg, (seen,) in zip(yaws_deg, drawn_looks(middle_hook, yaws_deg), strict=True):
        assert seen.id == "tool_1"
        assert yaw_error(seen.pose.yaw, math.radians(yaw_deg)) < math.radians(1.0), yaw_deg
        assert [(h.end, h.side) for h in seen.hooks] == [("middle", "left")], yaw_deg


# ----------------------------------------------------------------------------------------------------------------
# Rendered scenes.

def test_tools_lying_with_one_end_at_the_tables_near_edge_are_found(perception_ground_truth):
    scenario = default_scenario()
    for placement in scenario.tools[2:]:
        # Along W's x, the front end on the table's edge.
        placement.x = scenario.table.x_min + scenario.shapes[placement.name].handle_length / 2
    rig = Rig(scenario)
    record = rig.look()
    truth = rig.truth(perception_ground_truth)["tools"]
    assert len(record.of_kind("tool")) == 5 and not record.of_kind("unknown")
    for placement in scenario.tools:
        expected = truth[placement.name]
        (tool,) = [o for o in record.of_kind("tool") if np.linalg.norm([o.pose.x - expected.pose.x,
                                                                        o.pose.y - expected.pose.y]) < 0.02]
        assert sorted((h.side, h.end) for h in tool.hooks) == sorted((h.side, h.end) for h in expected.hooks)
        assert corner_distance(tool, expected) < 0.004, placement.name


def nearest_tool(record, pose: Pose2):
    """The tool of the record whose handle's centre is nearest (x, y) of `pose`, within 2 cm."""
    (tool,) = [o for o in record.of_kind("tool") if np.hypot(o.pose.x - pose.x, o.pose.y - pose.y) < 0.02]
    return tool


def test_tools_turned_half_a_turn_or_with_a_hook_at_the_front_are_seen_with_their_hooks_at_the_back(
        perception_ground_truth):
    scenario = default_scenario()
    # (shape, yaw) per tool of the default layout, and the frame and hooks perception reports: T's yaw from W's
    # x (the shape's own frame's, or half a turn from it), and its hooks' (end, side).
    cases = {"tool_a": ("hook_left_back", 180.0, 180.0, [("back", "left")]),
             "tool_b": ("hook_right_back", 180.0, 180.0, [("back", "right")]),
             "tool_c": ("hooks_both_back", 180.0, 180.0, [("back", "left"), ("back", "right")]),
             "tool_d": ("stick", 180.0, 0.0, []),  # no end to name: the end away from the robot
             "tool_e": ("hook_left_front", 0.0, 180.0, [("back", "right")])}  # its frame points at its hook
    for placement in scenario.tools:
        placement.shape, placement.yaw_deg = cases[placement.name][:2]
    rig = Rig(scenario)
    record = rig.look()
    truth = rig.truth(perception_ground_truth)["tools"]
    for placement in scenario.tools:
        _, _, yaw_deg, hooks = cases[placement.name]
        tool, expected = nearest_tool(record, Pose2(placement.x, placement.y, 0.0)), truth[placement.name]
        assert yaw_error(tool.pose.yaw, math.radians(yaw_deg)) < math.radians(1.0), placement.name
        assert sorted((h.end, h.side) for h in tool.hooks) == hooks, placement.name
        assert yaw_error(expected.pose.yaw, tool.pose.yaw) < math.radians(1.0), placement.name
        assert sorted((h.end, h.side) for h in expected.hooks) == hooks, placement.name
        assert corner_distance(tool, expected) < 0.004, placement.name


# Four tools far enough apart to turn each about its handle's centre to any yaw, and the yaws of their bodies in
# four looks, turned by up to 180 degrees between looks; the middle hook, whose hooks name no end, by less than a
# quarter turn at a time.
TURNED_BETWEEN_LOOKS = {"tool_a": ("hook_left_back", 0.48, -0.42, (0.0, 180.0, -100.0, 40.0)),
                        "tool_b": ("hook_left_front", 0.82, -0.42, (0.0, 150.0, 60.0, -120.0)),
                        "tool_c": ("hooks_both_back", 0.48, -0.78, (30.0, -120.0, 100.0, -90.0)),
                        "tool_d": ("middle_hook", 0.82, -0.78, (0.0, 60.0, 130.0, -160.0))}


def test_a_tool_turned_on_the_table_between_looks_keeps_its_id_its_shape_and_its_ends(perception_ground_truth):
    placements = [ToolPlacement(name, shape, x, y, yaw_deg=yaws[0])
                  for name, (shape, x, y, yaws) in TURNED_BETWEEN_LOOKS.items()]
    scenario = default_scenario(tool_sets=[*default_scenario().tool_sets, str(MODELS_DIR / "tools" / "unseen.yaml")],
                                tools=placements, teacher_tool="")
    rig = Rig(scenario)
    ids, shapes = {}, {}
    for look in range(4):
        for name, (_, x, y, yaws) in TURNED_BETWEEN_LOOKS.items():
            rig.move_body(name, RigidTransform(RotationMatrix.MakeZRotation(math.radians(yaws[look])),
                                               [x, y, scenario.table.top_z]))
        record = rig.look()
        truth = rig.truth(perception_ground_truth)["tools"]
        assert len(record.of_kind("tool")) == 4 and not record.of_kind("unknown"), look
        for name, (shape, x, y, yaws) in TURNED_BETWEEN_LOOKS.items():
            tool = nearest_tool(record, Pose2(x, y, 0.0))
            hooks = sorted((h.end, h.side) for h in tool.hooks)
            assert ids.setdefault(name, tool.id) == tool.id, (look, name)
            assert shapes.setdefault(name, hooks) == hooks, (look, name)
            if shape == "middle_hook":
                # Its frame follows its last estimate: its body's, as it was first seen (yaw 0).
                expected = tool_object(name, scenario.shapes[name], Pose2(x, y, math.radians(yaws[look])), turn=False)
            else:
                expected = truth[name]
            assert yaw_error(tool.pose.yaw, expected.pose.yaw) < math.radians(1.0), (look, name)
            assert hooks == sorted((h.end, h.side) for h in expected.hooks), (look, name)
            assert corner_distance(tool, expected) < 0.004, (look, name)
    assert shapes == {"tool_a": [("back", "left")], "tool_b": [("back", "right")],
                      "tool_c": [("back", "left"), ("back", "right")], "tool_d": [("middle", "left")]}


def test_a_slab_on_the_table_is_unknown_and_the_tools_are_still_tools(tmp_path):
    slab = tmp_path / "slab.yaml"
    slab.write_text("tools:\n  slab: {handle_length: 0.12, handle_width: 0.10}\n")
    base = default_scenario()
    base.tools[3].shape = "slab"  # where the stick lies
    scenario = default_scenario(tool_sets=[*base.tool_sets, str(slab)], tools=base.tools)
    record = Rig(scenario).look()
    assert [o.kind for o in record.objects] == ["cube", "tube"] + ["tool"] * 4 + ["unknown"]
    (unknown,) = record.of_kind("unknown")
    placement = scenario.tools[3]
    assert np.hypot(unknown.pose.x - placement.x, unknown.pose.y - placement.y) < 0.005
    assert sorted([unknown.extent.width_x, unknown.extent.width_y]) == pytest.approx([0.10, 0.12], abs=0.006)


def test_handle_bands_give_the_front_end_of_a_turned_handle_under_the_hand():
    scenario = default_scenario()
    placement = scenario.tools[0]
    placement.yaw_deg = 35.0
    rig = Rig(scenario)
    X_WT = Pose2(placement.x, placement.y, math.radians(35.0))
    front = X_WT.apply((-0.15, 0.0))
    rig.put_gripper(RigidTransform(RotationMatrix.MakeZRotation(math.radians(35.0)) @ R_WG_DOWN,
                                   [*X_WT.apply((-0.05, 0.0)), scenario.table.top_z + 0.25]))
    rgb = checked_pixels(rig.station.GetOutputPort("wrist_camera.rgb_image").Eval(rig.station_context),
                         camera_model(scenario.wrist_camera), "wrist_camera.rgb_image")
    top = scenario.table.top_z + scenario.shapes[placement.name].thickness
    bands = handle_bands(rgb, camera_model(scenario.wrist_camera), rig.frame(WRIST_CAMERA_FRAME),
                         scene_knowledge(scenario), top)
    band = min(bands, key=lambda b: np.linalg.norm(b.pose.apply((b.box.x_min, 0.0)) - front))
    assert band.ends_in_view[0]
    assert np.linalg.norm(band.pose.apply((band.box.x_min, 0.0)) - front) < 0.002  # the front end
    assert yaw_error(band.pose.yaw, math.radians(35.0)) < math.radians(1.0)
    assert band.box.width_y == pytest.approx(scenario.shapes[placement.name].handle_width, abs=0.002)


# The tool held (tool_a, a hook at the back, or tool_d, the stick) lying at yaw_deg, the gripper then turning it by
# turn_deg: its frame stays fixed to the gripper, on the same ends of the tool. The stick past W's y, where a first
# look would turn its frame round; tool_a with its hook's end towards the robot (its frame is its shape's), turned
# on past half a turn from W's x.
@pytest.mark.parametrize("index, yaw_deg, turn_deg", [(0, 30.0, 20.0), (3, 80.0, 20.0), (0, 150.0, 40.0)])
def test_a_turned_tool_held_in_the_gripper_is_tracked_with_its_yaw(perception_ground_truth, record_property,
                                                                   index, yaw_deg, turn_deg):
    # The tool alone, clear of the tube at any yaw.
    placement = default_scenario().tools[index]
    placement.x, placement.y, placement.yaw_deg = 0.62, -0.55, yaw_deg
    scenario = default_scenario(tools=[placement], teacher_tool="")
    shape = scenario.shapes[placement.name]
    rig = Rig(scenario)
    first = rig.look()
    (tool_id,) = [o.id for o in first.of_kind("tool") if np.hypot(o.pose.x - placement.x, o.pose.y - placement.y)
                  < 0.01]
    lift = 0.05
    # Held as the behaviours take it: across the handle, 7 cm from its centre towards its front end, the gripper
    # frame 6.5 mm above the tool's base; the tool and the gripper lifted 5 cm together.
    X_WTool = RigidTransform(RotationMatrix.MakeZRotation(math.radians(yaw_deg)),
                             [placement.x, placement.y, scenario.table.top_z + lift])
    X_ToolG = RigidTransform(R_WG_DOWN, [-0.07, 0.0, 0.0065])
    rig.put_gripper(X_WTool @ X_ToolG)
    rig.set_finger_gap(shape.handle_width)
    rig.move_body(placement.name, X_WTool)
    record = rig.look()
    assert record.held_tool == tool_id
    truth = rig.truth(perception_ground_truth)["tools"][placement.name]
    held = record.by_id(tool_id)
    errors = [(corner_distance(held, truth), yaw_error(held.pose.yaw, truth.pose.yaw))]
    # The gripper turns the tool by `turn_deg` as it carries it 4 cm: the tool's frame turns with it, and stays on
    # the same end of the tool, also past W's y.
    X_WG = rig.frame(GRIPPER_FRAME)
    X_WG = RigidTransform(RotationMatrix.MakeZRotation(math.radians(turn_deg)) @ X_WG.rotation(),
                          X_WG.translation() + [0.03, -0.02, 0.0])
    rig.put_gripper(X_WG)
    rig.move_body(placement.name, X_WG @ X_ToolG.inverse())
    record = rig.look()
    assert record.held_tool == tool_id
    held = record.by_id(tool_id)
    truth = tool_object(placement.name, shape, Pose2(*(X_WG @ X_ToolG.inverse()).translation()[:2],
                                                     math.radians(yaw_deg + turn_deg)), turn=False)
    errors.append((corner_distance(held, truth), yaw_error(held.pose.yaw, truth.pose.yaw)))
    record_property("held_tool_errors_mm_deg", [(round(1000 * e, 2), round(math.degrees(y), 2)) for e, y in errors])
    print(f"turned held tool: corner error (mm) and yaw error (degrees) before and after the turn: "
          f"{[(round(1000 * e, 2), round(math.degrees(y), 2)) for e, y in errors]}")
    for corner, yaw in errors:
        assert corner < 0.01 and yaw < math.radians(1.5)
    # The fingers open: nothing is held any more.
    rig.set_finger_gap(0.04)
    assert rig.look().held_tool is None


# A T and an L taken by the hook's end (grasp 2), as the behaviours take it: the wrist camera, close above the handle,
# sees its stub from the gripper's edge (CameraModel.hidden_top) to the hook, which reaches the image's border. The
# region is shorter along the handle than across a T's crossbar, and the dark gripper is as wide as a handle.
@pytest.mark.parametrize("shape, yaw_deg", [("hooks_both_back", 40.9), ("hook_right_back", -20.0)])
def test_a_tool_taken_by_its_hooks_end_is_seen_held_in_that_grasp(shape, yaw_deg):
    placement = ToolPlacement("tool_a", shape, 0.68, -0.45, yaw_deg=yaw_deg)
    scenario = default_scenario(tools=[placement], teacher_tool="")
    rig = Rig(scenario)
    (seen,) = rig.look().of_kind("tool")
    thickness = scenario.shapes[placement.name].thickness
    X_WG = grasp_pose(seen, 0.0, 2)
    rig.put_gripper_down(X_WG.x, X_WG.y, grasp_height(thickness), X_WG.yaw)
    rig.set_finger_gap(scenario.shapes[placement.name].handle_width)
    record = rig.look()
    assert (record.held_tool, record.held_grasp) == (seen.id, 2)
    held = record.by_id(seen.id)
    assert np.hypot(held.pose.x - seen.pose.x, held.pose.y - seen.pose.y) < 0.005
    assert yaw_error(held.pose.yaw, seen.pose.yaw) < math.radians(1.5)


def test_the_wrist_camera_is_looked_through_only_when_it_can_tell_something():
    knowledge = scene_knowledge(default_scenario())
    record = PrimitiveStates(1.0, (tool("tool_1", (0.45, -0.31, 0.75, -0.29)),))  # a handle 2 cm wide
    top = knowledge.table_z

    def hand(x, y, height):
        return RigidTransform(R_WG_DOWN, [x, y, top + height])

    open_fingers = 0.04
    held = Grasp("tool_1", Pose2(0.0, 0.0, 0.0))
    dark = PrimitiveStates(valid=False, reason="dark")
    assert not wrist_look_needed(dark, None, hand(0.6, -0.3, 0.2), 0.0, knowledge, 1.0)
    assert not wrist_look_needed(record, None, hand(0.6, -0.3, 0.6), open_fingers, knowledge, 1.0)  # high above
    assert not wrist_look_needed(record, None, hand(0.1, -0.3, 0.2), open_fingers, knowledge, 1.0)  # beside it
    # Low over the table, every WRIST_LOOK_PERIOD.
    assert wrist_look_needed(record, None, hand(0.6, -0.3, 0.25), open_fingers, knowledge, WRIST_LOOK_PERIOD)
    assert not wrist_look_needed(record, None, hand(0.6, -0.3, 0.25), open_fingers, knowledge, 0.1)
    # The fingers as far apart as a handle is wide: a grasp may begin, at every chance; a tool held: every period.
    closed = 0.02 + FINGERTIP_OVERLAP
    assert wrist_look_needed(record, None, hand(0.1, -0.3, 0.6), closed, knowledge, 0.1)
    assert wrist_look_needed(record, held, hand(0.1, -0.3, 0.6), closed, knowledge, WRIST_LOOK_PERIOD)
    assert not wrist_look_needed(record, held, hand(0.1, -0.3, 0.6), closed, knowledge, 0.1)


def test_a_look_at_a_dark_first_image_or_without_a_tube_is_flagged():
    dark = View((), 10.0)
    assert not world_record(PrimitiveStates(valid=False, reason="none"), dark, 0.0).valid
    assert "no tube and no cube" in world_record(PrimitiveStates(valid=False, reason="none"), View((), 200.0),
                                                 0.0).reason
