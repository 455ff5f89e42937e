"""The visual servo alone: a wrist image rendered with the hand over a tool, fixed on its input port."""

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.analysis import Simulator

from diagrams.station import AddBaxter, MakeStation, camera_model, scene_knowledge
from systems.baxter_names import GRIPPER_FRAME
from systems.messages import Box2, ServoRequest
from systems.tool_geometry import grasp_point
from systems.visual_servo import VisualServo

from support.stations import default_scenario, gripper_goals

HOVER = 0.25


def hovering(offset):
    """The station with the hand HOVER over tool_a's grasp point moved by `offset`, and that grasp point."""
    base = default_scenario()
    tool = base.tools[0]
    shape = base.shapes[tool.name]
    handle = Box2(tool.x - shape.handle_length / 2, tool.y - shape.handle_width / 2,
                  tool.x + shape.handle_length / 2, tool.y + shape.handle_width / 2)
    grasp = np.array(grasp_point(handle))
    (q,) = gripper_goals(base, [HOVER], *(grasp + offset))
    scenario = default_scenario(right_arm_posture=list(q))
    station = MakeStation(scenario)
    return scenario, station, station.CreateDefaultContext(), grasp


def servo_after_one_look(scenario, station, context, expected):
    plant = MultibodyPlant(0.0)
    AddBaxter(plant)
    plant.Finalize()
    servo = VisualServo(plant, camera_model(scenario.wrist_camera), scene_knowledge(scenario),
                        scenario.wrist_camera.fps)
    servo_context = servo.CreateDefaultContext()
    servo.GetInputPort("wrist_camera.rgb_image").FixValue(
        servo_context, station.GetOutputPort("wrist_camera.rgb_image").Eval(context))
    servo.GetInputPort("baxter.state").FixValue(servo_context, station.GetOutputPort("baxter.state").Eval(context))
    servo.GetInputPort("servo_request").FixValue(servo_context, ServoRequest(1, "tool_1", tuple(expected)))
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
