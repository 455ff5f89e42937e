"""The visual servo alone: a wrist image rendered with the hand over a tool, fixed on its input port."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from diagrams.station import MakeStation
from diagrams.system_config import MakeVisualServo
from systems.baxter_names import GRIPPER_FRAME
from systems.messages import Box2, Pose2, ServoRequest
from systems.tool_geometry import grasp_point

from support.stations import default_scenario, gripper_goals

HOVER = 0.25


def hovering(offset, tool_yaw_deg=0.0, turn_deg=0.0):
    """The station with tool_a lying at `tool_yaw_deg` and the hand HOVER over its grasp point moved by `offset`,
    the gripper turned along the handle and then by `turn_deg`; and that grasp point."""
    base = default_scenario()
    base.tools[0].yaw_deg = tool_yaw_deg
    tool = base.tools[0]
    shape = base.shapes[tool.name]
    X_WT = Pose2(tool.x, tool.y, np.radians(tool_yaw_deg))
    grasp = X_WT.apply(grasp_point(Box2(-shape.handle_length / 2, -shape.handle_width / 2, shape.handle_length / 2,
                                        shape.handle_width / 2)))
    (q,) = gripper_goals(base, [HOVER], *(grasp + offset), yaw=np.radians(tool_yaw_deg + turn_deg))
    scenario = default_scenario(right_arm_posture=list(q))
    scenario.tools[0].yaw_deg = tool_yaw_deg
    station = MakeStation(scenario)
    return scenario, station, station.CreateDefaultContext(), grasp


def servo_after_one_look(scenario, station, context, expected, expected_yaw=0.0):
    servo = MakeVisualServo(scenario)
    servo_context = servo.CreateDefaultContext()
    servo.GetInputPort("wrist_camera.rgb_image").FixValue(
        servo_context, station.GetOutputPort("wrist_camera.rgb_image").Eval(context))
    servo.GetInputPort("baxter.state").FixValue(servo_context, station.GetOutputPort("baxter.state").Eval(context))
    servo.GetInputPort("servo_request").FixValue(servo_context,
                                                 ServoRequest(1, "tool_1", tuple(expected), expected_yaw))
    Simulator(servo, servo_context).AdvanceTo(0.01)
    return servo.GetOutputPort("servo_status").Eval(servo_context)


def test_the_servo_moves_the_gripper_towards_the_grasp_point_it_sees():
    scenario, station, context, grasp = hovering(np.array([0.015, -0.02]))
    status = servo_after_one_look(scenario, station, context, grasp + [0.01, 0.01])
    plant = station.GetSubsystemByName("plant")
    p_WG = plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(plant.GetMyContextFromRoot(context)).translation()
    assert status.state == "servoing" and status.correction_id == 1
    assert status.error == pytest.approx(np.linalg.norm(grasp - p_WG[:2]), abs=2e-3)
    # The correction is `gain` of the way, towards where the tool really is (not where it was expected).
    expected_target = p_WG[:2] + 0.8 * (grasp - p_WG[:2])
    np.testing.assert_allclose(status.target_xy, expected_target, atol=2e-3)
    assert np.linalg.norm(status.pixel_error) > 20  # pixels


def test_the_servo_says_centred_over_the_grasp_point():
    scenario, station, context, grasp = hovering(np.zeros(2))
    status = servo_after_one_look(scenario, station, context, grasp)
    assert status.state == "centred" and status.error < 2e-3


def test_the_servo_says_it_lost_a_tool_that_is_not_there():
    scenario, station, context, grasp = hovering(np.zeros(2))
    status = servo_after_one_look(scenario, station, context, grasp + [0.0, 0.2])
    assert status.state == "lost" and "wrist camera" in status.reason


def test_the_servo_turns_the_gripper_along_the_handle():
    scenario, station, context, grasp = hovering(np.zeros(2), turn_deg=8.0)
    status = servo_after_one_look(scenario, station, context, grasp)
    assert status.state == "servoing"  # under the grasp point, but turned across the handle
    assert np.degrees(status.yaw_error) == pytest.approx(-8.0, abs=0.5)
    assert np.degrees(status.target_yaw) == pytest.approx(8.0 - 0.8 * 8.0, abs=0.5)


@pytest.mark.parametrize("tool_yaw_deg", [40.0, -75.0])
def test_the_servo_says_centred_over_a_turned_tools_grasp_point(tool_yaw_deg):
    scenario, station, context, grasp = hovering(np.zeros(2), tool_yaw_deg)
    status = servo_after_one_look(scenario, station, context, grasp, np.radians(tool_yaw_deg))
    assert status.state == "centred", status
    assert status.error < 2e-3 and abs(status.yaw_error) < 0.02


def test_the_servo_measures_the_grasp_point_from_the_turned_tools_front_end():
    """From the end the tool's yaw says is its front (the robot's side), whichever way the gripper lies."""
    scenario, station, context, grasp = hovering(np.array([0.01, 0.0]), 40.0)
    status = servo_after_one_look(scenario, station, context, grasp, np.radians(40.0))
    assert status.state == "servoing"
    plant = station.GetSubsystemByName("plant")
    p_WG = plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(plant.GetMyContextFromRoot(context)).translation()
    np.testing.assert_allclose(status.target_xy, p_WG[:2] + 0.8 * (grasp - p_WG[:2]), atol=2e-3)


@pytest.mark.parametrize("tool_yaw_deg", [180.0, -176.0])
def test_the_servo_measures_from_the_back_end_when_the_gripper_hides_the_front_one(tool_yaw_deg):
    """A tool turned about half a turn, taken by the end away from the robot with the gripper at about yaw 0 (the
    wrist turned least, tool_geometry.grasp_yaw): the gripper hides that end in the wrist image (the image's first
    rows, CameraModel.hidden_top), so the handle's band ends at the gripper's edge. The grasp point is then measured
    from the back end, the handle's length from it."""
    scenario, station, context, grasp = hovering(np.array([-0.015, 0.0]), tool_yaw_deg, turn_deg=180.0)
    shape = scenario.shapes[scenario.tools[0].name]
    servo = MakeVisualServo(scenario)
    servo_context = servo.CreateDefaultContext()
    servo.GetInputPort("wrist_camera.rgb_image").FixValue(
        servo_context, station.GetOutputPort("wrist_camera.rgb_image").Eval(context))
    servo.GetInputPort("baxter.state").FixValue(servo_context, station.GetOutputPort("baxter.state").Eval(context))
    servo.GetInputPort("servo_request").FixValue(servo_context, ServoRequest(
        1, "tool_1", tuple(grasp), np.radians(tool_yaw_deg), shape.handle_length))
    Simulator(servo, servo_context).AdvanceTo(0.01)
    status = servo.GetOutputPort("servo_status").Eval(servo_context)
    assert status.state == "servoing", status
    plant = station.GetSubsystemByName("plant")
    p_WG = plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(plant.GetMyContextFromRoot(context)).translation()
    np.testing.assert_allclose(status.target_xy, p_WG[:2] + 0.8 * (grasp - p_WG[:2]), atol=2e-3)
