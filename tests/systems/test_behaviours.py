"""The behaviour dispatch as a plain function, and as a system with fixed inputs."""

import dataclasses
import math

import pytest
from pydrake.systems.analysis import Simulator

from systems.action_kinds import action_kinds
from systems.behaviours import Behaviours, BehaviourSettings, BehaviourState, Observations, next_behaviour
from systems.messages import (
    ActiveAction,
    ArmStatus,
    Box2,
    ControllerStatus,
    DetectedObject,
    GripperStatus,
    Hook,
    Pose2,
    PrimitiveGoal,
    PrimitiveStates,
    ServoStatus,
    wrap_angle,
)
from systems.tool_geometry import grasp_point, grasp_yaw, in_grasp

SETTINGS = BehaviourSettings()
HOLDING = action_kinds("tube").holding
TOOL = DetectedObject.square_to_world("tool", "tool_1", Box2(0.40, -0.31, 0.70, -0.24),
                                      handle=Box2(0.40, -0.31, 0.70, -0.29),
                                      hooks=(Hook(Box2(0.688, -0.29, 0.70, -0.24), "back", "left"),))
CUBE = DetectedObject.square_to_world("cube", "cube", Box2(0.63, -0.11, 0.68, -0.06))
TUBE = DetectedObject.square_to_world("tube", "tube", Box2(0.55, -0.192, 0.812, -0.048),
                                      free_space=Box2(0.55, -0.18, 0.80, -0.06))
STATES = PrimitiveStates(0.0, (TOOL, CUBE, TUBE))
HERE = (0.48, -0.30, 0.07)
STILL_HERE, NO_GRIPPER, NO_SERVO, NO_GOAL = ArmStatus(p_WG=HERE), GripperStatus(), ServoStatus(), PrimitiveGoal()


def observe(active, arm=STILL_HERE, gripper=NO_GRIPPER, servo=NO_SERVO, goal=NO_GOAL):
    return Observations(active, STATES, goal, arm, gripper, servo)


def action(name, step, *args):
    """The action: find_tool and grip_tool take tool_1 in grasp 1 unless told, the others tool_1 alone."""
    default = ("tool_1", "tool_1_grasp_1") if name in ("find_tool", "grip_tool") else ("tool_1",)
    return ActiveAction(name, args or default, 0, step, "running")


def arrive(state, p=HERE):
    return ArmStatus(state.arm_goal.goal_id, "arrived", "", p)


def test_find_tool_hovers_servos_then_descends():
    find = action("find_tool", 1)
    state = next_behaviour(BehaviourState(), observe(find), SETTINGS, HOLDING)
    assert state.report == ControllerStatus("running", 1, "find_tool")
    assert state.gripper_goal.command == "open"
    assert not state.arm_goal.straight
    grasp = tuple(TOOL.pose.apply(grasp_point(TOOL.handle)))
    assert state.arm_goal.p_WG == pytest.approx((*grasp, SETTINGS.table_z + SETTINGS.hover_height))
    state = next_behaviour(state, observe(find, arm=arrive(state)), SETTINGS, HOLDING)
    assert state.phase == "servo" and state.servo_request.tool == "tool_1"
    assert state.servo_request.p_W_expected == pytest.approx(grasp)
    request = state.servo_request.request_id
    correction = ServoStatus(request, "servoing", 1, (0.49, -0.31), 0.014)
    state = next_behaviour(state, observe(find, servo=correction), SETTINGS, HOLDING)
    assert state.arm_goal.p_WG[:2] == pytest.approx((0.49, -0.31)) and state.arm_goal.straight
    centred = ServoStatus(request, "centred", 1, (0.49, -0.31), 0.001)
    there = arrive(state, (0.49, -0.31, 0.07))
    state = next_behaviour(state, observe(find, arm=there, servo=centred), SETTINGS, HOLDING)
    assert state.phase == "descend"
    assert state.arm_goal.p_WG == pytest.approx((0.49, -0.31, SETTINGS.table_z + SETTINGS.grasp_height))
    state = next_behaviour(state, observe(find, arm=arrive(state)), SETTINGS, HOLDING)
    assert state.report == ControllerStatus("done", 1, "find_tool")


def test_find_tool_fails_when_the_servo_loses_the_tool():
    find = action("find_tool", 1)
    state = next_behaviour(BehaviourState(), observe(find), SETTINGS, HOLDING)
    state = next_behaviour(state, observe(find, arm=arrive(state)), SETTINGS, HOLDING)
    lost = ServoStatus(state.servo_request.request_id, "lost", 0, reason="no tool in view")
    state = next_behaviour(state, observe(find, servo=lost), SETTINGS, HOLDING)
    assert state.report.state == "failed" and "no tool in view" in state.report.message


def test_find_tool_fails_for_a_tool_perception_does_not_see():
    state = next_behaviour(BehaviourState(), observe(action("find_tool", 1, "tool_9", "tool_9_grasp_1")), SETTINGS,
                           HOLDING)
    assert state.report.state == "failed" and "tool_9" in state.report.message


@pytest.mark.parametrize("holding, expected", [(True, "done"), (False, "failed")])
def test_grip_tool_is_done_only_when_something_is_held(holding, expected):
    grip = action("grip_tool", 2)
    state = next_behaviour(BehaviourState(), observe(grip), SETTINGS, HOLDING)
    assert state.gripper_goal.command == "close"
    status = GripperStatus(state.gripper_goal.goal_id, "close", True, holding, 0.02 if holding else 0.0)
    state = next_behaviour(state, observe(grip, gripper=status), SETTINGS, HOLDING)
    assert state.report.state == expected


def test_position_tool_waits_for_the_solver_then_lifts_carries_and_lowers():
    position = action("position_tool", 3, "tool_1", "tool_1_hook_1", "cube", "tube")
    state = next_behaviour(BehaviourState(), observe(position, goal=PrimitiveGoal(step=2)), SETTINGS, HOLDING)
    assert state.phase == "start" and state.arm_goal.goal_id == 0  # nothing moves without a pose
    # The tool's frame (its handle's centre, 0.55, -0.30) is to move by (-0.003, 0.175).
    goal = PrimitiveGoal(step=3, solved=True, tool_pose=Pose2(0.547, -0.125), reason="")
    state = next_behaviour(state, observe(position, goal=goal), SETTINGS, HOLDING)
    transport = SETTINGS.table_z + SETTINGS.transport_height
    assert state.phase == "lift" and state.arm_goal.p_WG == pytest.approx((0.48, -0.30, transport))
    state = next_behaviour(state, observe(position, arm=arrive(state), goal=goal), SETTINGS, HOLDING)
    assert state.phase == "carry" and state.arm_goal.p_WG == pytest.approx((0.477, -0.125, transport))
    state = next_behaviour(state, observe(position, arm=arrive(state), goal=goal), SETTINGS, HOLDING)
    assert state.arm_goal.p_WG == pytest.approx((0.477, -0.125, SETTINGS.table_z + SETTINGS.place_height))
    lowered = observe(position, arm=arrive(state), goal=goal)
    state = next_behaviour(state, lowered, SETTINGS, HOLDING)
    assert state.phase == "observing" and state.report.state == "running"  # until the global camera has looked
    state = next_behaviour(state, dataclasses.replace(lowered, time=SETTINGS.look_period + 0.05), SETTINGS, HOLDING)
    assert state.report.state == "done"


def test_position_tool_fails_without_a_pose():
    position = action("position_tool", 3, "tool_1", "tool_1_hook_1", "cube", "tube")
    goal = PrimitiveGoal(step=3, solved=False, reason="dropped([touching(...)])")
    state = next_behaviour(BehaviourState(), observe(position, goal=goal), SETTINGS, HOLDING)
    assert state.report.state == "failed" and "dropped" in state.report.message


def test_pull_cube_pulls_until_the_tool_and_the_cube_before_its_hook_are_past_the_mouth():
    pull = action("pull_cube", 4, "tool_1", "tool_1_hook_1", "cube", "tube")
    state = next_behaviour(BehaviourState(), observe(pull), SETTINGS, HOLDING)
    distance = TOOL.world_box().x_max - TUBE.pose.x + SETTINGS.pull_margin
    assert state.arm_goal.straight
    assert state.arm_goal.p_WG == pytest.approx((HERE[0] - distance, HERE[1], HERE[2]))


def test_the_reach_tasks_pull_drags_the_cube_along_the_zones_axis_to_its_centre():
    """The zone turned 15 degrees, its centre 0.20 m before the cube's along its axis: the gripper goes 0.20 m back
    along that axis, whatever the tool, turned as it is."""
    yaw = math.radians(15.0)
    zone = DetectedObject("zone", "zone", Pose2(0.70, -0.10, yaw), Box2(-0.07, -0.10, 0.07, 0.10))
    cube = DetectedObject("cube", "cube", zone.pose.compose(Pose2(0.20, 0.0)), Box2(-0.025, -0.025, 0.025, 0.025))
    states = PrimitiveStates(0.0, (TOOL, cube, zone), held_tool="tool_1", held_grasp=1)
    settings = BehaviourSettings(task="reach", pull_until="cube_at")
    pull = action("pull_cube", 4, "tool_1", "tool_1_hook_1", "cube", "zone")
    state = next_behaviour(BehaviourState(), Observations(pull, states, NO_GOAL, STILL_HERE, NO_GRIPPER, NO_SERVO),
                           settings, action_kinds("reach").holding)
    assert state.arm_goal.straight and state.arm_goal.yaw == pytest.approx(STILL_HERE.yaw)
    assert state.arm_goal.p_WG == pytest.approx((HERE[0] - 0.20 * math.cos(yaw), HERE[1] - 0.20 * math.sin(yaw),
                                                 HERE[2]))


def test_after_the_drag_the_reach_tasks_tool_is_lifted_and_drawn_back_clear_of_the_zone():
    """The zone at yaw 0, its near edge at x 0.63; the tool's back end, after the drag, at 0.70: lifted to the
    transport height, then 0.07 + clear_margin back, then still until the global camera has looked."""
    zone = DetectedObject("zone", "zone", Pose2(0.70, -0.10, 0.0), Box2(-0.07, -0.10, 0.07, 0.10))
    cube = DetectedObject("cube", "cube", Pose2(0.70, -0.10, 0.0), Box2(-0.025, -0.025, 0.025, 0.025))
    states = PrimitiveStates(0.0, (TOOL, cube, zone), held_tool="tool_1", held_grasp=1)
    settings = BehaviourSettings(task="reach", pull_until="cube_at", clear_margin=0.02)
    holding = action_kinds("reach").holding
    pull = action("pull_cube", 4, "tool_1", "tool_1_hook_1", "cube", "zone")

    def seen(arm):
        return Observations(pull, states, NO_GOAL, arm, NO_GRIPPER, NO_SERVO)
    state = next_behaviour(BehaviourState(), seen(STILL_HERE), settings, holding)
    state = next_behaviour(state, seen(arrive(state)), settings, holding)
    assert state.phase == "lifting"
    assert state.arm_goal.p_WG == pytest.approx((HERE[0], HERE[1], settings.table_z + settings.transport_height))
    lifted = (HERE[0], HERE[1], settings.table_z + settings.transport_height)
    state = next_behaviour(state, seen(arrive(state, lifted)), settings, holding)
    assert state.phase == "clearing" and state.arm_goal.straight
    assert state.arm_goal.p_WG == pytest.approx((HERE[0] - (0.70 - 0.63 + 0.02), HERE[1], lifted[2]))
    state = next_behaviour(state, seen(arrive(state)), settings, holding)
    assert state.phase == "observing"


def test_a_dropped_tool_fails_the_action():
    pull = action("pull_cube", 4, "tool_1", "tool_1_hook_1", "cube", "tube")
    state = dataclasses.replace(BehaviourState(), gripper_goal=dataclasses.replace(BehaviourState().gripper_goal,
                                                                                   goal_id=5, command="close"))
    dropped = GripperStatus(5, "close", True, False, 0.0)
    state = next_behaviour(state, observe(pull, gripper=dropped), SETTINGS, HOLDING)
    assert state.report.state == "failed" and "dropped" in state.report.message


def test_an_ik_failure_fails_the_action_with_its_reason():
    away = action("move_tool_away", 5, "tool_1", "cube")
    state = next_behaviour(BehaviourState(), observe(away), SETTINGS, HOLDING)
    failed = ArmStatus(state.arm_goal.goal_id, "failed", "no joint angles put right_gripper at ...", HERE)
    state = next_behaviour(state, observe(away, arm=failed), SETTINGS, HOLDING)
    assert state.report.state == "failed" and "inverse kinematics" in state.report.message


def test_nothing_happens_without_a_running_plan():
    waiting = ActiveAction(plan_status="waiting")
    assert next_behaviour(BehaviourState(), observe(waiting), SETTINGS, HOLDING) == BehaviourState()


def test_the_system_reports_for_the_active_step():
    behaviours = Behaviours(SETTINGS)
    context = behaviours.CreateDefaultContext()
    inputs = {"active_action": action("ungrip_tool", 6), "primitive_states": STATES, "primitive_goal": PrimitiveGoal(),
              "arm_status": ArmStatus(), "gripper_status": GripperStatus(), "servo_status": ServoStatus()}
    for name, value in inputs.items():
        behaviours.GetInputPort(name).FixValue(context, value)
    Simulator(behaviours, context).AdvanceTo(0.01)  # one periodic update
    assert behaviours.GetOutputPort("gripper_goal").Eval(context).command == "open"
    assert behaviours.GetOutputPort("controller_status").Eval(context) == ControllerStatus("running", 6, "ungrip_tool")


# A turned scene: the tube's axis at 30 degrees, a tool lying at 70 degrees (its back end away from the robot).
TUBE_YAW, TOOL_YAW = math.radians(30.0), math.radians(70.0)
TURNED_TOOL = DetectedObject("tool", "tool_1", Pose2(0.62, -0.45, TOOL_YAW), Box2(-0.15, -0.01, 0.15, 0.04),
                             handle=Box2(-0.15, -0.01, 0.15, 0.01),
                             hooks=(Hook(Box2(0.138, 0.01, 0.15, 0.04), "back", "left"),))
TURNED_TUBE = DetectedObject("tube", "tube", Pose2(0.58, -0.20, TUBE_YAW), Box2(0.0, -0.072, 0.262, 0.072),
                             free_space=Box2(0.0, -0.06, 0.25, 0.06))
TURNED_CUBE = DetectedObject("cube", "cube", TURNED_TUBE.pose.compose(Pose2(0.105, 0.035)),
                             Box2(-0.025, -0.025, 0.025, 0.025))
TURNED_STATES = PrimitiveStates(0.0, (TURNED_TOOL, TURNED_CUBE, TURNED_TUBE))


def observe_turned(active, arm=STILL_HERE, servo=NO_SERVO, goal=NO_GOAL, states=TURNED_STATES):
    return Observations(active, states, goal, arm, NO_GRIPPER, servo)


def test_find_tool_turns_the_gripper_along_a_turned_handle_and_the_servo_corrects_its_yaw():
    find = action("find_tool", 1)
    state = next_behaviour(BehaviourState(), observe_turned(find), SETTINGS, HOLDING)
    grasp = tuple(TURNED_TOOL.pose.apply(grasp_point(TURNED_TOOL.handle)))
    assert state.arm_goal.p_WG[:2] == pytest.approx(grasp) and state.arm_goal.yaw == pytest.approx(TOOL_YAW)
    state = next_behaviour(state, observe_turned(find, arm=arrive(state)), SETTINGS, HOLDING)
    assert state.servo_request.yaw_expected == pytest.approx(TOOL_YAW)  # which end of the handle is its front
    request = state.servo_request.request_id
    correction = ServoStatus(request, "servoing", 1, (0.50, -0.33), 0.01, target_yaw=1.2, yaw_error=0.03)
    state = next_behaviour(state, observe_turned(find, servo=correction), SETTINGS, HOLDING)
    assert state.arm_goal.p_WG[:2] == pytest.approx((0.50, -0.33)) and state.arm_goal.yaw == pytest.approx(1.2)
    centred = ServoStatus(request, "centred", 1, (0.50, -0.33), 0.001, target_yaw=1.2, yaw_error=0.001)
    there = ArmStatus(state.arm_goal.goal_id, "arrived", "", (0.50, -0.33, 0.07), 1.21)
    state = next_behaviour(state, observe_turned(find, arm=there, servo=centred), SETTINGS, HOLDING)
    assert state.phase == "descend" and state.arm_goal.straight
    assert state.arm_goal.p_WG == pytest.approx((0.50, -0.33, SETTINGS.table_z + SETTINGS.grasp_height))
    assert state.arm_goal.yaw == pytest.approx(1.21)  # straight down, turned as the servo left it


def test_find_tool_in_grasp_2_aims_at_the_other_end_and_the_servo_measures_from_it():
    find = action("find_tool", 1, "tool_1", "tool_1_grasp_2")
    state = next_behaviour(BehaviourState(), observe_turned(find), SETTINGS, HOLDING)
    held = in_grasp(TURNED_TOOL, 2)
    grasp = tuple(held.pose.apply(grasp_point(held.handle)))
    # 0.10 from the handle's +x end, where grasp 1 is 0.10 from its -x end
    assert tuple(TURNED_TOOL.pose.inverse().apply(grasp)) == pytest.approx((TURNED_TOOL.handle.x_max - 0.10,
                                                                             TURNED_TOOL.handle.center[1]))
    assert state.arm_goal.p_WG[:2] == pytest.approx(grasp)
    assert state.arm_goal.yaw == pytest.approx(grasp_yaw(held.pose.yaw, TUBE_YAW))
    state = next_behaviour(state, observe_turned(find, arm=arrive(state)), SETTINGS, HOLDING)
    assert state.servo_request.yaw_expected == pytest.approx(wrap_angle(TOOL_YAW + math.pi))


@pytest.mark.parametrize("tool_deg, tube_deg, expected_deg", [
    (70.0, 30.0, 70.0), (-85.0, -45.0, -85.0), (0.0, 0.0, 0.0),
    # A tool along W's y keeps its frame from an earlier look: its back end may point to the robot's right.
    (100.0, 0.0, 100.0), (-100.0, 0.0, -100.0),
    # Half a turn from its frame: the gripper still lies along the handle, the turn to the tube the least.
    (180.0, 0.0, 0.0)])
def test_the_grasp_yaw_is_along_the_handle_and_keeps_the_wrist_in_range_at_the_placement(tool_deg, tube_deg,
                                                                                      expected_deg):
    yaw = grasp_yaw(math.radians(tool_deg), math.radians(tube_deg))
    assert math.degrees(wrap_angle(yaw - math.radians(expected_deg))) == pytest.approx(0.0, abs=1e-9)


def test_position_tool_turns_the_held_tool_to_the_tubes_axis():
    position = action("position_tool", 3, "tool_1", "tool_1_hook_1", "cube", "tube")
    held = dataclasses.replace(TURNED_STATES, held_tool="tool_1", held_grasp=1)
    # The gripper holds the tool at its grasp point, turned along it.
    X_WG = Pose2(*TURNED_TOOL.pose.apply(grasp_point(TURNED_TOOL.handle)), TOOL_YAW)
    arm = ArmStatus(p_WG=(X_WG.x, X_WG.y, -0.17), yaw=X_WG.yaw)
    X_WT_target = TURNED_TUBE.pose.compose(Pose2(0.02, 0.0))
    goal = PrimitiveGoal(step=3, solved=True, tool_pose=X_WT_target, reason="")
    state = next_behaviour(BehaviourState(), observe_turned(position, arm=arm, goal=goal, states=held), SETTINGS,
                           HOLDING)
    assert state.phase == "lift" and state.arm_goal.yaw == pytest.approx(TOOL_YAW)
    state = next_behaviour(state, observe_turned(position, arm=arrive(state), goal=goal, states=held), SETTINGS,
                           HOLDING)
    assert state.phase == "carry"
    carried = state.arm_goal
    # Where the gripper goes, the tool it holds (fixed in the gripper) is at the target, turned as the tube.
    X_WG_target = Pose2(carried.p_WG[0], carried.p_WG[1], carried.yaw)
    X_WT = X_WG_target.compose(X_WG.inverse().compose(TURNED_TOOL.pose))
    assert (X_WT.x, X_WT.y) == pytest.approx((X_WT_target.x, X_WT_target.y), abs=1e-9)
    assert wrap_angle(X_WT.yaw - TUBE_YAW) == pytest.approx(0.0, abs=1e-9)
    assert carried.yaw == pytest.approx(TUBE_YAW)  # the gripper along the handle, the handle along the tube


def test_pull_cube_pulls_along_the_tubes_axis_until_the_tools_back_end_is_past_the_mouth():
    pull = action("pull_cube", 4, "tool_1", "tool_1_hook_1", "cube", "tube")
    placed = DetectedObject("tool", "tool_1", TURNED_TUBE.pose.compose(Pose2(0.02, 0.0)), TURNED_TOOL.extent,
                            handle=TURNED_TOOL.handle, hooks=TURNED_TOOL.hooks)
    held = PrimitiveStates(0.0, (placed, TURNED_CUBE, TURNED_TUBE), held_tool="tool_1", held_grasp=1)
    here = ArmStatus(p_WG=(0.55, -0.22, -0.165), yaw=TUBE_YAW)
    state = next_behaviour(BehaviourState(), observe_turned(pull, arm=here, states=held), SETTINGS, HOLDING)
    distance = 0.02 + 0.15 + SETTINGS.pull_margin  # the handle's back end, 0.17 behind the mouth, then the margin
    axis = (math.cos(TUBE_YAW), math.sin(TUBE_YAW))
    assert state.arm_goal.straight and state.arm_goal.yaw == pytest.approx(TUBE_YAW)
    assert state.arm_goal.p_WG == pytest.approx((0.55 - distance * axis[0], -0.22 - distance * axis[1], -0.165))


def test_pull_cube_holds_still_until_the_global_camera_has_looked_at_where_it_left_the_cube():
    pull = action("pull_cube", 4, "tool_1", "tool_1_hook_1", "cube", "tube")
    settings = dataclasses.replace(SETTINGS, look_period=0.5)
    state = next_behaviour(BehaviourState(), observe(pull), settings, HOLDING)
    arrived = dataclasses.replace(observe(pull, arm=arrive(state)), time=8.8)  # still by 8.95
    state = next_behaviour(state, arrived, settings, HOLDING)
    assert state.report.state == "running"
    for t, expected in ((9.0, "running"), (9.04, "running"), (9.05, "done")):  # the look at 9.0, recorded
        state = next_behaviour(state, dataclasses.replace(arrived, time=t), settings, HOLDING)
        assert state.report.state == expected, t
