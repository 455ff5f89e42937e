"""Perception: Algorithm 1 on shapes drawn here, the ObjectDetector on rendered scenes (the default one, recoloured
tools, dim light, the wrist camera over a tool and with a tool in the gripper), bad images, the random
placements, the annotated snapshots and the speed figures."""

import copy
import dataclasses
import json

import cv2
import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.analysis import Simulator
from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

from diagrams.apps.bench_perception import bench_perception
from diagrams.apps.snapshot import write_snapshots
from diagrams.experiments.randomize import randomized_scenario, with_cube
from diagrams.scenario import ScenarioError
from diagrams.scenario_checks import check_scenario
from diagrams.station import MakeStation
from diagrams.system_config import camera_model, scene_knowledge
from systems.baxter_names import WRIST_CAMERA_FRAME
from systems.messages import Box2, Hook, Pose2, bounding_box, box_corners, wrap_angle
from systems.perception.camera import CameraModel, Projector, checked_pixels, pixels_to_plane, plane_to_pixels
from systems.perception.contours import edge_map, find_contours, grey_of
from systems.perception.detection import detect_objects
from systems.perception.footprints import footprint_of, polygon_features
from systems.perception.object_detector import LookLog
from systems.perception.record import MIN_BRIGHTNESS
from systems.perception.shapes import END_BALANCE, Knowledge, classify_cube, hook_order, hooked_end

from support.rig import Rig
from support.stations import default_scenario


def corner_error(box, truth) -> float:
    """The largest difference between the min/max corner points of two boxes (the second may be a tuple)."""
    truth = truth.corners() if hasattr(truth, "corners") else truth
    return float(np.max(np.abs(np.array(box.corners()) - np.array(truth))))


def in_world(o, box):
    """The box in W around a box of an object's (or a detection's) own frame."""
    return bounding_box(o.pose.apply(box_corners(box)))


W = Pose2(0.0, 0.0, 0.0)  # the world frame, for footprints measured in it


# ----------------------------------------------------------------------------------------------------------------
# Algorithm 1 on shapes drawn with cv2, seen by a camera 1 m above the plane z = 0, looking straight down with
# the global camera's orientation (image up is +x, image right is -y): 1 pixel is 1 mm.

CAMERA = CameraModel(600, 500, 1000.0, 1000.0, 299.5, 249.5)
X_WC_DOWN = RigidTransform(RollPitchYaw(np.radians([180.0, 0.0, -90.0])), [0.0, 0.0, 1.0])
FLAT = Knowledge(table_z=0.0, tube_floor_z=0.0, tube_top_z=0.06, cube_size=0.05, tool_thickness=0.0)
TABLE, GREEN, RED = (205, 190, 160), (40, 110, 60), (215, 30, 25)
HANDLE = (-0.15, -0.01, 0.15, 0.01)


def drawing(boxes, colour=GREEN, z=0.0) -> np.ndarray:
    """An image of boxes (x_min, y_min, x_max, y_max) on the plane at height z, filled with one colour."""
    rgb = np.full((CAMERA.height, CAMERA.width, 3), TABLE, np.uint8)
    for box in boxes:
        corners = plane_to_pixels([box[:2], box[2:]], z, CAMERA, X_WC_DOWN)
        (u0, v0), (u1, v1) = np.sort(corners, axis=0)
        # Pixel (c, r) covers [c, c + 1): fill those whose centres are inside.
        cv2.rectangle(rgb, (int(round(u0)), int(round(v0))), (int(round(u1)) - 1, int(round(v1)) - 1), colour, -1)
    return rgb


def tool_detections(rgb):
    return detect_objects(rgb, CAMERA, X_WC_DOWN, FLAT).of_kind("tool")


def test_pixels_and_the_table_plane_are_inverse():
    xy = np.random.default_rng(0).uniform(-0.2, 0.2, (20, 2))
    pixels = plane_to_pixels(xy, 0.05, CAMERA, X_WC_DOWN)
    np.testing.assert_allclose(pixels_to_plane(pixels - 0.5, CAMERA, X_WC_DOWN, 0.05), xy, atol=1e-12)
    # Image up is +x, image right is -y.
    (u0, v0), (u1, v1) = plane_to_pixels([[0.0, 0.0], [0.1, 0.1]], 0.0, CAMERA, X_WC_DOWN)
    assert v1 < v0 and u1 < u0


def test_the_camera_sees_points_in_its_image_with_a_margin_and_not_behind_it():
    projector = Projector(CAMERA, X_WC_DOWN)
    # 1 pixel is 1 mm on the plane z = 0: the image spans x within 0.25 m and y within 0.3 m of the centre.
    assert projector.sees([[0.0, 0.0], [0.24, 0.29], [-0.24, -0.29]], 0.0)
    assert projector.sees([[0.22, 0.0]], 0.0, margin=20) and not projector.sees([[0.24, 0.0]], 0.0, margin=20)
    assert not projector.sees([[0.0, 0.0], [0.0, 0.31]], 0.0)
    assert not projector.sees([[0.0, 0.0]], 1.5)  # above the camera, which looks down


def test_a_drawn_square_is_a_cube_like_convex_four_gon():
    square = (0.02, -0.03, 0.07, 0.02)
    rgb = drawing([square], RED, z=FLAT.table_z + FLAT.cube_size)
    contours = find_contours(edge_map(grey_of(rgb)))
    faces = [i for i in range(len(contours.points)) if contours.is_hole(i)]
    assert len(faces) == 1
    top = FLAT.table_z + FLAT.cube_size
    footprint = footprint_of(Projector(CAMERA, X_WC_DOWN).rays(contours.boundary(faces[0])), top, top, W)
    features = polygon_features(footprint.outline())
    assert (features.vertices, features.convex, features.rectilinear) == (4, True, True)
    # Smoothing rounds the corners by a pixel or so: the polygon's area and perimeter are a little short.
    assert features.area == pytest.approx(0.05 ** 2, rel=0.1)
    assert features.perimeter == pytest.approx(0.2, rel=0.05)
    assert classify_cube(footprint, FLAT) is not None
    (cube,) = detect_objects(rgb, CAMERA, X_WC_DOWN, FLAT).of_kind("cube")
    assert corner_error(in_world(cube, cube.extent), square) < 0.0015


def prism_corners(x0, y0, x1, y1, z0, z1):
    return np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])


def image_of(points_W):
    """Continuous image coordinates of points, as the renderer samples them (pixel c covers [c, c + 1))."""
    p_C = X_WC_DOWN.inverse().multiply(np.asarray(points_W).T)
    return np.column_stack([CAMERA.fx * p_C[0] / p_C[2] + CAMERA.cx, CAMERA.fy * p_C[1] / p_C[2] + CAMERA.cy])


@pytest.mark.parametrize("center", [(0.0, 0.0), (0.15, 0.2), (-0.18, -0.2), (0.2, -0.05)])
def test_the_inner_bounds_of_a_prisms_silhouette_on_its_base_and_top_planes_are_its_footprint(center):
    # A box 66 mm tall seen from 1 m: its silhouette, the hull of its eight corners, shows the side faces that
    # look towards the camera; on each side one projection is exact and the other too large.
    box = (center[0] - 0.13, center[1] - 0.07, center[0] + 0.13, center[1] + 0.07)
    silhouette = cv2.convexHull(image_of(prism_corners(*box, 0.0, 0.066)).astype(np.float32)).reshape(-1, 2)
    on_base = pixels_to_plane(silhouette - 0.5, CAMERA, X_WC_DOWN, 0.0)
    assert np.ptp(on_base[:, 0]) > box[2] - box[0] + 0.003 or np.ptp(on_base[:, 1]) > box[3] - box[1] + 0.003
    footprint = footprint_of(Projector(CAMERA, X_WC_DOWN).rays(silhouette - 0.5), 0.0, 0.066, W)
    assert corner_error(footprint.box(), box) <= footprint.cell + 1e-6  # the raster's cell


@pytest.mark.parametrize("center", [(0.0, 0.0), (0.15, 0.2), (-0.18, -0.2)])
def test_the_outer_bounds_of_a_floor_seen_between_walls_on_the_floor_and_top_planes_are_the_floor(center):
    # The floor 6 mm up, seen through the opening between walls 66 mm up: the walls hide a strip of it on the
    # sides the camera looks over, the floor's own edge bounds it on the others.
    inner = (center[0] - 0.125, center[1] - 0.06, center[0] + 0.125, center[1] + 0.06)
    floor = image_of(prism_corners(*inner, 0.006, 0.006)[::2])
    opening = image_of(prism_corners(*inner, 0.066, 0.066)[::2])
    _, visible = cv2.intersectConvexConvex(cv2.convexHull(floor.astype(np.float32)),
                                           cv2.convexHull(opening.astype(np.float32)))
    visible = visible.reshape(-1, 2)
    on_floor = pixels_to_plane(visible - 0.5, CAMERA, X_WC_DOWN, 0.006)
    if center != (0.0, 0.0):
        assert min(np.ptp(on_floor[:, 0]) - 0.25, np.ptp(on_floor[:, 1]) - 0.12) < -0.003  # partly hidden
    footprint = footprint_of(Projector(CAMERA, X_WC_DOWN).rays(visible - 0.5), 0.006, 0.066, W, combine="outer")
    assert corner_error(footprint.box(), inner) <= footprint.cell + 1e-6


@pytest.mark.parametrize("hook, yaw", [
    ((0.125, 0.01, 0.15, 0.06), 0.0),
    # The hook at the end towards the robot, on the robot's right: the tool's frame points at it, half a turn from
    # W's, and it is a left hook at the back.
    ((-0.15, -0.06, -0.125, -0.01), np.pi),
])
def test_an_l_shape_is_a_tool_with_one_hook_at_its_back_end_and_its_side(hook, yaw):
    (tool,) = tool_detections(drawing([HANDLE, hook]))
    assert [(h.end, h.side) for h in tool.hooks] == [("back", "left")]
    assert abs(wrap_angle(tool.pose.yaw - yaw)) < 1e-9
    assert (tool.features.vertices, tool.features.convex) == (6, False)
    assert corner_error(in_world(tool, tool.handle), HANDLE) < 0.0015
    assert corner_error(in_world(tool, tool.hooks[0].box), hook) < 0.0015


def test_a_t_shape_is_a_tool_with_two_hooks_or_a_middle_hook():
    both = [HANDLE, (0.125, 0.01, 0.15, 0.05), (0.125, -0.05, 0.15, -0.01)]
    (tool,) = tool_detections(drawing(both))
    assert sorted((h.end, h.side) for h in tool.hooks) == [("back", "left"), ("back", "right")]
    assert tool.features.vertices == 8
    (tool,) = tool_detections(drawing([HANDLE, (-0.0125, 0.01, 0.0125, 0.06)]))
    assert [(h.end, h.side) for h in tool.hooks] == [("middle", "left")]
    assert tool.features.vertices == 8


def test_the_hooks_name_the_back_end_they_are_nearer_by_their_area_weighted_mean():
    handle = Box2(*HANDLE)

    def hook(x, width=0.025, length=0.05, side="left"):
        """A hook centred at x along the handle."""
        y = (0.01, 0.01 + length) if side == "left" else (-0.01 - length, -0.01)
        return Box2(x - width / 2, y[0], x + width / 2, y[1])

    assert hooked_end(handle, []) == 0  # a stick
    assert hooked_end(handle, [hook(0.1375)]) == 1 and hooked_end(handle, [hook(-0.1375, side="right")]) == -1
    assert hooked_end(handle, [hook(0.1375), hook(0.1375, side="right")]) == 1  # a T
    assert hooked_end(handle, [hook(0.0)]) == 0  # a middle hook
    assert hooked_end(handle, [hook(0.10), hook(-0.10, side="right")]) == 0  # balanced about the centre
    # A hook twice as wide outweighs the other: the mean is a third of the way from the centre to it.
    assert hooked_end(handle, [hook(-0.12, width=0.03), hook(0.12, width=0.015)]) == -1
    # END_BALANCE is a part of the handle's length: 3 cm of 0.30 m names no end, a millimetre more does.
    assert END_BALANCE * handle.width_x == pytest.approx(0.03)
    assert hooked_end(handle, [hook(0.0295)]) == 0 and hooked_end(handle, [hook(-0.0305)]) == -1


def test_a_long_thin_rectangle_is_a_stick_and_a_square_slab_is_no_tool():
    (stick,) = tool_detections(drawing([(-0.15, -0.008, 0.15, 0.008)]))
    assert stick.hooks == () and stick.features.convex and stick.features.vertices == 4
    assert tool_detections(drawing([(-0.06, -0.06, 0.06, 0.06)])) == ()


def test_polygon_features_of_an_l():
    features = polygon_features(np.array([[0, 0], [0.3, 0], [0.3, 0.07], [0.275, 0.07], [0.275, 0.02], [0, 0.02]]))
    assert features.vertices == 6 and not features.convex and features.rectilinear
    assert sorted(round(a) for a in features.angles) == [90, 90, 90, 90, 90, 270]
    assert features.area == pytest.approx(0.3 * 0.02 + 0.025 * 0.05)
    assert features.perimeter == pytest.approx(2 * 0.3 + 2 * 0.07)


# ----------------------------------------------------------------------------------------------------------------
# The system on rendered scenes.

def hooks_of(record, object_id=None):
    """The (end, side) of each hook of a record's object (or of an object)."""
    tool = record.by_id(object_id) if object_id is not None else record
    return sorted((h.end, h.side) for h in tool.hooks)


def test_the_default_scene_with_ids_numbered_from_the_robots_left(perception_ground_truth):
    rig = Rig(default_scenario())
    record = rig.look()
    truth = rig.truth(perception_ground_truth)
    assert record.valid and record.held_tool is None
    assert [o.id for o in record.objects] == ["cube", "tube", "tool_1", "tool_2", "tool_3", "tool_4", "tool_5"]
    # tool_a lies furthest to the robot's left (+y), tool_e furthest to its right.
    for object_id, name in zip(["tool_1", "tool_2", "tool_3", "tool_4", "tool_5"],
                               ["tool_a", "tool_b", "tool_c", "tool_d", "tool_e"], strict=True):
        assert hooks_of(record, object_id) == hooks_of(truth["tools"][name])
        assert corner_error(record.by_id(object_id).world_box(), truth["tools"][name].world_box()) < 0.005
    # The free space is the floor between the walls, the cube in it notwithstanding.
    tube = record.by_id("tube")
    free_space = truth["tube"].part_in_world(truth["tube"].free_space)
    assert corner_error(tube.part_in_world(tube.free_space), free_space) < 0.005


def test_the_cube_pulled_out_of_the_tube_is_found_on_the_table(perception_ground_truth):
    rig = Rig(default_scenario())
    before = rig.look()
    tube, size = rig.scenario.tube, rig.scenario.cube.size
    # Out of the mouth and on the table, as after a successful pull.
    rig.move_body("cube", [tube.mouth_x - 0.06, tube.center_y + 0.02, rig.scenario.table.top_z + size / 2])
    after = rig.look()
    truth = rig.truth(perception_ground_truth)
    assert corner_error(after.by_id("cube").world_box(), truth["cube"].world_box()) < 0.005
    assert after.by_id("cube").world_box().x_max < after.by_id("tube").world_box().x_min
    assert after.by_id("tube") == before.by_id("tube")


def test_recoloured_and_renamed_tools_are_detected_the_same(perception_ground_truth):
    base = default_scenario()
    recoloured = copy.deepcopy(base)
    colours = [[0.8, 0.1, 0.1, 1.0], [0.1, 0.2, 0.8, 1.0], [0.95, 0.95, 0.95, 1.0], [0.5, 0.3, 0.6, 1.0],
               [0.1, 0.1, 0.1, 1.0]]
    for placement, colour in zip(recoloured.tools, colours, strict=True):
        placement.color = colour
        recoloured.shapes[f"renamed_{placement.name}"] = recoloured.shapes.pop(placement.name)
        placement.name = f"renamed_{placement.name}"
    recoloured.teacher_tool = f"renamed_{base.teacher_tool}"
    check_scenario(recoloured)
    records = []
    for scenario in (base, recoloured):
        rig = Rig(scenario)
        record = rig.look()
        truth = rig.truth(perception_ground_truth)["tools"]
        for object_id, placement in zip([o.id for o in record.of_kind("tool")], scenario.tools, strict=True):
            assert corner_error(record.by_id(object_id).world_box(), truth[placement.name].world_box()) < 0.003
        records.append(record)
    green, other = records
    assert [o.id for o in other.objects] == [o.id for o in green.objects]
    assert [hooks_of(other, o.id) for o in other.of_kind("tool")] == [hooks_of(green, o.id)
                                                                       for o in green.of_kind("tool")]


def test_detection_holds_at_half_the_light(perception_ground_truth):
    scenario = default_scenario()
    rig = Rig(dataclasses.replace(scenario, light=dataclasses.replace(scenario.light, intensity=0.5)))
    record = rig.look()
    truth = rig.truth(perception_ground_truth)
    assert record.valid
    assert [o.kind for o in record.objects] == ["cube", "tube"] + ["tool"] * 5
    assert corner_error(record.by_id("cube").world_box(), truth["cube"].world_box()) < 0.005
    assert corner_error(record.by_id("tube").world_box(), truth["tube"].world_box()) < 0.005


@pytest.mark.parametrize("intensity", [0.1, 0.25])
def test_too_little_light_is_flagged_with_a_reason_and_no_objects(intensity):
    scenario = default_scenario()
    record = Rig(dataclasses.replace(scenario, light=dataclasses.replace(scenario.light, intensity=intensity))).look()
    assert not record.valid and record.objects == ()
    assert "too dark" in record.reason and f"{MIN_BRIGHTNESS:.0f}" in record.reason


def test_before_its_first_look_the_detector_says_it_has_seen_nothing():
    rig = Rig(default_scenario())
    rig.fix_inputs()
    record = rig.record()
    assert not record.valid and record.objects == () and "no image" in record.reason


def test_the_output_copies_the_state_and_each_camera_is_looked_at_at_its_rate_when_needed():
    rig = Rig(default_scenario())
    rig.fix_inputs()
    simulator = Simulator(rig.detector, rig.context)
    simulator.AdvanceTo(0.0)
    first = rig.record()
    assert first.valid and first.time == 0.0
    simulator.AdvanceTo(0.45)
    # The arm at home, beside the table: the wrist camera has nothing to tell and is not looked through (10 Hz).
    assert rig.record() == first
    assert rig.detector.looks(rig.context) == LookLog(global_camera=(0.0,))
    # The hand low over a tool: the wrist camera is looked through every WRIST_LOOK_PERIOD (a tick of its rate).
    placement = rig.scenario.tools[0]
    rig.put_gripper_down(placement.x, placement.y, 0.30, yaw=np.pi / 2)
    rig.fix_inputs()
    simulator.AdvanceTo(1.05)
    record = rig.record()
    assert record.valid and record.time == pytest.approx(1.0)
    looks = rig.detector.looks(rig.context)
    assert looks.global_camera == pytest.approx((0.0, 0.5, 1.0)) and looks.wrist_camera == pytest.approx((0.5, 1.0))
    # The output changes only with an update.
    dark = ImageRgba8U(rig.scenario.global_camera.width, rig.scenario.global_camera.height)
    rig.detector.GetInputPort("global_camera.rgb_image").FixValue(rig.context, dark)
    assert rig.record() is record or rig.record() == record
    simulator.AdvanceTo(1.55)  # past the global camera's look (2 Hz) at 1.5 s, at the dark image
    assert not rig.record().valid


def test_ids_stay_with_their_tools_when_they_move():
    rig = Rig(default_scenario())
    before = rig.look()
    placement = rig.scenario.tools[1]  # tool_b, seen as tool_2
    rig.move_body(placement.name, [placement.x + 0.02, placement.y - 0.01, rig.scenario.table.top_z])
    after = rig.look()
    assert [o.id for o in after.objects] == [o.id for o in before.objects]
    moved = np.array(after.by_id("tool_2").world_box().corners()) - before.by_id("tool_2").world_box().corners()
    np.testing.assert_allclose(moved, [0.02, -0.01, 0.02, -0.01], atol=0.0015)
    assert after.by_id("tool_1") == before.by_id("tool_1")


# tool_a at yaw 0 and turned by half a turn, its hook at the end towards the robot: the wrist camera sees it in the
# frame of its shape as the global camera does (docs/conventions.md, "Tool frame"), its hook at the back.
@pytest.mark.parametrize("yaw_deg", [0.0, 180.0])
def test_the_wrist_camera_over_a_tool_gives_its_box(perception_ground_truth, record_property, yaw_deg):
    scenario = default_scenario()
    scenario.tools[0].yaw_deg = yaw_deg
    rig = Rig(scenario)
    rig.look()  # the arm at home: the global camera sees everything
    placement = rig.scenario.tools[0]
    # Turned a quarter, the tool's length runs across the wrist camera's wider field.
    rig.put_gripper_down(placement.x, placement.y, 0.30, yaw=np.pi / 2)
    record = rig.look()
    truth = rig.truth(perception_ground_truth)["tools"][placement.name]
    X_WC = rig.plant.GetFrameByName(WRIST_CAMERA_FRAME).CalcPoseInWorld(rig.plant_context)
    rgb = rig.station.GetOutputPort("wrist_camera.rgb_image").Eval(rig.station_context).data[:, :, :3]
    seen = detect_objects(rgb, camera_model(rig.scenario.wrist_camera), X_WC, scene_knowledge(rig.scenario))
    tool = record.by_id("tool_1")
    # The record took the wrist camera's box, in the tool's frame.
    assert min(np.max(np.abs(tool.corners() - d.corners())) for d in seen.of_kind("tool")) < 1e-9
    assert abs(wrap_angle(tool.pose.yaw - np.radians(yaw_deg))) < np.radians(1.0)
    assert [(h.end, h.side) for h in tool.hooks] == [(h.end, h.side) for h in truth.hooks] == [("back", "left")]
    errors = [corner_error(tool.world_box(), truth.world_box()),
              corner_error(tool.part_in_world(tool.handle), truth.part_in_world(truth.handle))]
    errors += [corner_error(tool.part_in_world(h.box), truth.part_in_world(t.box))
               for h, t in zip(tool.hooks, truth.hooks, strict=True)]
    record_property("wrist_corner_error_mm", round(1000 * max(errors), 2))
    print(f"wrist camera over a tool: corner error max {1000 * max(errors):.2f} mm")
    assert max(errors) < 0.003
    # The tube, which the arm now hides from the global camera, keeps its place.
    assert record.by_id("tube") == rig.look().by_id("tube")


def test_a_tool_held_in_the_gripper_is_still_detected_from_the_wrist_camera(perception_ground_truth,
                                                                             record_property):
    rig = Rig(default_scenario())
    rig.look()
    placement, shape = rig.scenario.tools[0], rig.scenario.shapes[rig.scenario.tools[0].name]
    lift = 0.05
    grasp_x = placement.x - 0.07  # where the behaviours grasp: 8 cm from the handle's front end
    # Held: the gripper frame 6.5 mm above the tool's base, the fingers on the handle, all lifted 5 cm.
    rig.put_gripper_down(grasp_x, placement.y, 0.0065 + lift)
    rig.set_finger_gap(shape.handle_width)
    rig.move_body(placement.name, [placement.x, placement.y, rig.scenario.table.top_z + lift])
    record = rig.look()
    assert record.held_tool == "tool_1"
    truth = rig.truth(perception_ground_truth)["tools"][placement.name].world_box()
    error = corner_error(record.by_id("tool_1").world_box(), truth)
    # 1 cm: the behaviours place the hook by this box; the detector's errors are a few millimetres.
    assert error < 0.01
    # Carried 6 cm to the right and 3 cm forward, the tool goes with the gripper.
    rig.put_gripper_down(grasp_x + 0.03, placement.y - 0.06, 0.0065 + lift)
    rig.move_body(placement.name, [placement.x + 0.03, placement.y - 0.06, rig.scenario.table.top_z + lift])
    record = rig.look()
    truth = rig.truth(perception_ground_truth)["tools"][placement.name].world_box()
    moved = corner_error(record.by_id("tool_1").world_box(), truth)
    record_property("held_tool_corner_error_mm", [round(1000 * error, 2), round(1000 * moved, 2)])
    print(f"held tool: corner error {1000 * error:.2f} mm, after carrying it {1000 * moved:.2f} mm")
    assert record.held_tool == "tool_1" and moved < 0.01
    # The fingers open: nothing is held any more.
    rig.set_finger_gap(0.04)
    assert rig.look().held_tool is None


def test_an_image_of_the_wrong_size_or_type_is_a_clear_error():
    camera = camera_model(default_scenario().global_camera)
    with pytest.raises(ValueError, match=r"global_camera.rgb_image: expected a 800x600 image .* got 640x480"):
        checked_pixels(ImageRgba8U(640, 480), camera, "global_camera.rgb_image")
    with pytest.raises(ValueError, match=r"wrist_camera.rgb_image: expected an ImageRgba8U .* got Image"):
        checked_pixels(ImageDepth32F(800, 600), camera, "wrist_camera.rgb_image")
    rig = Rig(default_scenario())
    # Drake itself refuses a depth image on a colour image port, naming the port and both types.
    with pytest.raises(RuntimeError, match=r"expected value of type .* for input port 'global_camera.rgb_image'"):
        rig.detector.GetInputPort("global_camera.rgb_image").FixValue(rig.context,
                                                                       AbstractValue.Make(ImageDepth32F(800, 600)))
    rig.fix_inputs()
    rig.detector.GetInputPort("wrist_camera.rgb_image").FixValue(rig.context, ImageRgba8U(320, 200))
    with pytest.raises(ValueError, match=r"wrist_camera.rgb_image: expected a 640x400 image .* got 320x200"):
        rig.detector.ExecuteForcedEvents(rig.context, publish=False)


# ----------------------------------------------------------------------------------------------------------------
# Random placements, snapshots, speed.

def test_randomized_scenarios_are_reproducible_valid_and_leave_the_input_alone():
    base = default_scenario()
    original = copy.deepcopy(base)
    a, b, c = randomized_scenario(base, 7), randomized_scenario(base, 7), randomized_scenario(base, 8)
    assert repr(base) == repr(original)
    assert repr(a) == repr(b) and repr(a) != repr(c) and a.seed == 7
    for s in (a, c):
        check_scenario(s)
    moved = with_cube(a, "right", 0.02)
    assert (moved.cube.side, moved.cube.depth) == ("right", 0.02) and a.cube.depth != 0.02
    with pytest.raises(ScenarioError, match="depth"):
        with_cube(a, "left", a.tube.inner_length)


def test_snapshots_mark_the_detections(tmp_path):
    scenario = default_scenario()
    station = MakeStation(scenario)
    written = write_snapshots(station, station.CreateDefaultContext(), tmp_path, scenario=scenario)
    names = sorted(p.name for p in written)
    assert names == ["detections.json", "global_camera.png", "global_camera_detections.png", "wrist_camera.png",
                     "wrist_camera_detections.png"]
    raw, marked = (cv2.imread(str(tmp_path / n)) for n in ("global_camera.png", "global_camera_detections.png"))
    assert raw.shape == marked.shape and np.count_nonzero(np.any(raw != marked, axis=2)) > 500
    # The record as JSON: ids, kinds, centres, yaws, extents and hooks, as the detector gives them.
    detections = json.loads((tmp_path / "detections.json").read_text())
    record = Rig(scenario).look()
    assert [o["id"] for o in detections["objects"]] == [o.id for o in record.objects]
    assert detections["seen_by"]["global_camera"] and not detections["seen_by"]["wrist_camera"]
    for o, expected in zip(detections["objects"], record.objects, strict=True):
        assert o["kind"] == expected.kind and o["extent"] == list(expected.extent.corners())
        assert o["center"] == pytest.approx(expected.pose.apply(expected.extent.center))
        assert o["pose"]["yaw_deg"] == pytest.approx(np.degrees(expected.pose.yaw))
        if expected.kind == "tool":
            assert [(h["side"], h["end"], h["at"]) for h in o["hooks"]] == [
                (h.side, h.end, pytest.approx(expected.hook_at(h))) for h in expected.hooks]
    assert [p.name for p in write_snapshots(station, station.CreateDefaultContext(), tmp_path / "raw")] == [
        "wrist_camera.png", "global_camera.png"]


def test_bench_perception_reports_milliseconds_per_frame():
    figures = bench_perception(default_scenario(), frames=2)
    for camera in ("global_camera", "wrist_camera"):
        row = figures[camera]
        assert row["frames"] == 2 and row["objects_seen"] > 0
        assert 0 < row["detect_ms"] and 0 < row["render_ms"] and 0 < row["render_and_detect_ms"]


def test_hooks_are_numbered_from_the_back_and_at_one_place_left_before_right_whatever_a_millimetre_says():
    """A T at the back seen twice, its right hook's end a millimetre further back in one look, and a rake with a
    second pair of hooks in the middle."""
    left, right = Hook(Box2(0.125, 0.01, 0.150, 0.05), "back", "left"), Hook(Box2(0.126, -0.05, 0.151, -0.01), "back",
                                                                             "right")
    assert hook_order([right, left]) == hook_order([left, right]) == (left, right)
    middle_right = Hook(Box2(-0.01, -0.05, 0.01, -0.01), "middle", "right")
    middle_left = Hook(Box2(-0.011, 0.01, 0.009, 0.05), "middle", "left")
    assert hook_order([middle_right, right, middle_left, left]) == (left, right, middle_left, middle_right)
