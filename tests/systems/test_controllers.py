"""The IK and gripper controllers alone, with fixed inputs."""

import dataclasses

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

import systems.ik_controller as ik_controller
from diagrams.scene_geometry import tube_footprint, tube_inner
from diagrams.system_config import MakeIkWorld
from systems.arm_kinematics import (
    gripper_down,
    gripper_yaw,
    right_arm_indices,
    right_arm_velocity_limits,
    wrist_index,
    wrist_turn,
)
from systems.baxter_names import BAXTER_JOINTS, FINGER_JOINTS, LEFT_ARM_JOINTS, RIGHT_ARM_JOINTS
from systems.gripper_controller import OPEN_WIDTH, GripperController, closing_command
from systems.ik_controller import STEP_JUMP, IkController, cartesian_steps, joint_waypoints
from systems.messages import ArmGoal, Box2, DetectedObject, GripperGoal, PrimitiveStates

from support.stations import default_scenario, gripper_goals


def baxter_state(scenario, finger=0.0, finger_speed=0.0):
    x = np.zeros(2 * len(BAXTER_JOINTS))
    x[[BAXTER_JOINTS.index(j) for j in RIGHT_ARM_JOINTS]] = scenario.right_arm_posture
    x[[BAXTER_JOINTS.index(j) for j in LEFT_ARM_JOINTS]] = scenario.left_arm_posture
    left, right = (BAXTER_JOINTS.index(j) for j in FINGER_JOINTS)
    x[left], x[right] = finger, -finger
    x[len(BAXTER_JOINTS) + left], x[len(BAXTER_JOINTS) + right] = finger_speed, -finger_speed
    return x


@pytest.fixture(scope="module")
def scenario():
    return default_scenario()


def ik_controller_after(scenario, goal, t):
    world, plant = MakeIkWorld(scenario)
    controller = IkController(world, plant, scenario.right_arm_posture)
    simulator = Simulator(controller)
    context = simulator.get_mutable_context()
    controller.GetInputPort("baxter.state").FixValue(context, baxter_state(scenario))
    controller.GetInputPort("arm_goal").FixValue(context, goal)
    controller.GetInputPort("primitive_states").FixValue(context, PrimitiveStates())
    simulator.AdvanceTo(t)
    return controller, context, plant


def gripper_at(plant, q_arm):
    context = plant.CreateDefaultContext()
    q = plant.GetPositions(context)
    q[[plant.GetJointByName(j).position_start() for j in RIGHT_ARM_JOINTS]] = q_arm
    plant.SetPositions(context, q)
    return plant.GetFrameByName("right_gripper").CalcPoseInWorld(context)


def test_ik_controller_holds_the_home_posture_without_a_goal(scenario):
    controller, context, _ = ik_controller_after(scenario, ArmGoal(), 0.2)
    desired = controller.GetOutputPort("right_arm.desired_state").Eval(context)
    np.testing.assert_allclose(desired[:7], scenario.right_arm_posture)
    np.testing.assert_allclose(desired[7:], 0.0)
    assert controller.GetOutputPort("arm_status").Eval(context).state == "idle"


@pytest.mark.parametrize("straight", [False, True])
def test_ik_controller_plans_a_smooth_motion_to_the_goal_within_velocity_limits(scenario, straight):
    goal = ArmGoal(7, (0.48, -0.30, -0.08), straight=straight)
    controller, context, plant = ik_controller_after(scenario, goal, 0.01)
    plan = context.get_abstract_state(0).get_value()
    trajectory = plan.trajectory
    assert plan.goal_id == 7 and not plan.failed_reason
    X_WG = gripper_at(plant, trajectory.value(trajectory.end_time()).ravel())
    np.testing.assert_allclose(X_WG.translation(), goal.p_WG, atol=2e-4)
    np.testing.assert_allclose(X_WG.rotation().matrix()[:, 2], [0, 0, -1], atol=2e-3)  # pointing down
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 200)
    speeds = np.array([np.abs(trajectory.EvalDerivative(t, 1).ravel()) for t in times])
    limits = right_arm_velocity_limits(plant)
    assert np.all(speeds <= limits)
    # The commanded start is where the arm is: no jump.
    np.testing.assert_allclose(trajectory.value(trajectory.start_time()).ravel(), scenario.right_arm_posture,
                               atol=1e-9)
    assert controller.GetOutputPort("arm_status").Eval(context).state == "moving"


def test_ik_controller_moves_a_pointing_down_gripper_along_a_straight_line():
    (q_above,) = gripper_goals(default_scenario(), [0.10], 0.48, -0.30)
    scenario = default_scenario(right_arm_posture=list(q_above))
    goal = ArmGoal(1, (0.62, -0.12, scenario.table.top_z + 0.03), straight=True)
    _, context, plant = ik_controller_after(scenario, goal, 0.01)
    trajectory = context.get_abstract_state(0).get_value().trajectory
    p0 = gripper_at(plant, q_above).translation()
    direction = (np.asarray(goal.p_WG) - p0) / np.linalg.norm(np.asarray(goal.p_WG) - p0)
    for t in np.linspace(trajectory.start_time(), trajectory.end_time(), 200):
        offset = gripper_at(plant, trajectory.value(t).ravel()).translation() - p0
        assert np.linalg.norm(offset - (offset @ direction) * direction) < 2e-3


def test_ik_controller_turns_the_gripper_evenly_on_a_straight_line_to_the_goals_yaw():
    (q_above,) = gripper_goals(default_scenario(), [0.10], 0.48, -0.30)
    scenario = default_scenario(right_arm_posture=list(q_above))
    goal = ArmGoal(1, (0.58, -0.20, scenario.table.top_z + 0.10), straight=True, yaw=np.radians(60.0))
    controller, context, plant = ik_controller_after(scenario, goal, 0.01)
    trajectory = context.get_abstract_state(0).get_value().trajectory
    X_end = gripper_at(plant, trajectory.value(trajectory.end_time()).ravel())
    np.testing.assert_allclose(X_end.translation(), goal.p_WG, atol=2e-4)
    np.testing.assert_allclose(X_end.rotation().matrix(), gripper_down(goal.yaw).matrix(), atol=2e-3)
    p0 = gripper_at(plant, q_above).translation()
    for t in np.linspace(trajectory.start_time(), trajectory.end_time(), 50):
        X = gripper_at(plant, trajectory.value(t).ravel())
        np.testing.assert_allclose(X.rotation().matrix()[:, 2], [0, 0, -1], atol=3e-3)  # pointing down
        # As far turned as it is along the line (the two go together, step by step).
        along = np.linalg.norm(X.translation() - p0) / np.linalg.norm(np.asarray(goal.p_WG) - p0)
        assert gripper_yaw(X.rotation()) == pytest.approx(along * goal.yaw, abs=np.radians(3.0))
    assert controller.GetOutputPort("arm_status").Eval(context).state == "moving"


@pytest.mark.parametrize("yaw_deg", [90.0, -90.0, 60.0])
def test_a_free_move_to_a_turned_gripper_turns_the_wrist_not_the_forearm(scenario, yaw_deg):
    """From home, the gripper down over a tool turned along its handle: the same arm as unturned, the wrist joint
    turned (one solve from home can roll the forearm over and bend the wrist back instead)."""
    goal = ArmGoal(2, (0.60, -0.30, scenario.table.top_z + 0.25), yaw=np.radians(yaw_deg))
    _, context, plant = ik_controller_after(scenario, goal, 0.01)
    plan = context.get_abstract_state(0).get_value()
    assert not plan.failed_reason
    q_end = plan.trajectory.value(plan.trajectory.end_time()).ravel()
    _, unturned_context, _ = ik_controller_after(scenario, ArmGoal(2, goal.p_WG), 0.01)
    unturned = unturned_context.get_abstract_state(0).get_value().trajectory
    q_unturned = unturned.value(unturned.end_time()).ravel()
    np.testing.assert_allclose(gripper_at(plant, q_end).rotation().matrix(), gripper_down(goal.yaw).matrix(),
                               atol=2e-3)
    # The arm's redundancy lets the other joints give a little; the other branch is more than 2 rad away.
    np.testing.assert_allclose(q_end[:6], q_unturned[:6], atol=0.5)
    assert q_end[6] == pytest.approx(q_unturned[6] - goal.yaw, abs=0.5)


def test_ik_plans_with_fingers_measured_a_little_off_their_coupling():
    """Squeezing a handle, the simulated fingers are micrometres off the model's mimic joint, which inverse
    kinematics keeps: the controller plans with them coupled."""
    (q_low,) = gripper_goals(default_scenario(), [0.0145], 0.58, -0.16)
    scenario = default_scenario(right_arm_posture=list(q_low))
    world, plant = MakeIkWorld(scenario)
    controller = IkController(world, plant, scenario.right_arm_posture)
    simulator = Simulator(controller)
    context = simulator.get_mutable_context()
    state = baxter_state(scenario, finger=0.0096)
    state[BAXTER_JOINTS.index(FINGER_JOINTS[1])] -= 5e-6
    controller.GetInputPort("baxter.state").FixValue(context, state)
    controller.GetInputPort("arm_goal").FixValue(context, ArmGoal(1, (0.56, -0.16, scenario.table.top_z + 0.0145),
                                                                  straight=True))
    controller.GetInputPort("primitive_states").FixValue(context, PrimitiveStates())
    simulator.AdvanceTo(0.01)
    assert controller.GetOutputPort("arm_status").Eval(context).state == "moving"


def flipping_solver(solve, flips):
    """solve_gripper_pose, but its first `flips` solutions of each goal land on another branch (the first joint
    half a turn away), as SNOPT's now and then do."""
    calls = {}

    def solve_and_flip(plant, q_seed, X_WG, **kwargs):
        result = solve(plant, q_seed, X_WG, **kwargs)
        key = tuple(np.round(X_WG.translation(), 9))
        calls[key] = calls.get(key, 0) + 1
        if calls[key] <= flips:
            q = result.q.copy()
            q[0] += 3.0
            return dataclasses.replace(result, q=q)
        return result
    return solve_and_flip


def lift_with_flips(scenario, monkeypatch, flips):
    """The waypoints of a straight lift by 5 cm from home, each step's first `flips` solutions on the other
    branch."""
    world, plant = MakeIkWorld(scenario)
    plant_context = plant.GetMyMutableContextFromRoot(world.CreateDefaultContext())
    q = plant.GetPositions(plant_context).copy()
    q[right_arm_indices(plant)] = scenario.right_arm_posture
    goal = ArmGoal(1, tuple(gripper_at(plant, scenario.right_arm_posture).translation() + [0.0, 0.0, 0.05]),
                   straight=True)
    monkeypatch.setattr(ik_controller, "solve_gripper_pose", flipping_solver(ik_controller.solve_gripper_pose, flips))
    return joint_waypoints(plant, plant_context, q, goal, 0.02)


@pytest.mark.parametrize("flips", [1, 3])
def test_a_straight_step_that_lands_on_the_arms_other_branch_is_solved_again_next_to_the_arm(scenario, monkeypatch,
                                                                                             flips):
    qs, reason = lift_with_flips(scenario, monkeypatch, flips)
    assert reason == "" and len(qs) > 2
    assert all(np.max(np.abs(b - a)) <= STEP_JUMP for a, b in zip(qs, qs[1:], strict=False))


def test_a_straight_step_with_only_the_other_branch_is_refused(scenario, monkeypatch):
    qs, reason = lift_with_flips(scenario, monkeypatch, 99)
    assert qs == [] and "flip its wrist" in reason


def test_the_wrist_turns_the_way_that_keeps_its_joint_within_its_limits(scenario):
    _, plant = MakeIkWorld(scenario)
    q = plant.GetPositions(plant.CreateDefaultContext())
    assert wrist_turn(plant, q, np.radians(-100.0)) == pytest.approx(np.radians(-100.0))
    q[wrist_index(plant)] = 2.9  # near the upper limit (3.059): the wrist joint turns by minus the turn
    assert wrist_turn(plant, q, np.radians(-100.0)) == pytest.approx(np.radians(260.0))
    assert wrist_turn(plant, q, np.radians(100.0)) == pytest.approx(np.radians(100.0))


def test_ik_controller_reports_an_unreachable_goal_and_holds_still(scenario):
    controller, context, _ = ik_controller_after(scenario, ArmGoal(3, (2.0, 0.0, 0.0)), 0.5)
    status = controller.GetOutputPort("arm_status").Eval(context)
    assert status.state == "failed" and status.goal_id == 3
    assert "p_WG [2.0, 0.0, 0.0]" in status.reason
    desired = controller.GetOutputPort("right_arm.desired_state").Eval(context)
    np.testing.assert_allclose(desired[:7], scenario.right_arm_posture)


def test_cartesian_steps_end_at_the_goal_and_are_short():
    steps = cartesian_steps(np.zeros(3), np.array([0.1, 0.0, -0.05]), 0.02)
    np.testing.assert_allclose(steps[-1], [0.1, 0.0, -0.05])
    gaps = np.linalg.norm(np.diff(np.vstack([np.zeros(3)] + steps), axis=0), axis=1)
    assert np.all(gaps <= 0.02 + 1e-12) and len(steps) == 6


def gripper_outputs(goal, finger, finger_speed=0.0, kp=2000.0):
    controller = GripperController(finger_kp=kp, force_limit=15.0)
    context = controller.CreateDefaultContext()
    controller.GetInputPort("gripper_goal").FixValue(context, goal)
    controller.GetInputPort("baxter.state").FixValue(context, baxter_state(default_scenario(), finger, finger_speed))
    return (controller.GetOutputPort("gripper.position_command").Eval(context)[0],
            controller.GetOutputPort("gripper_status").Eval(context))


def test_gripper_opens_fully():
    command, status = gripper_outputs(GripperGoal(1, "open"), finger=0.0)
    assert command == OPEN_WIDTH and not status.holding and not status.settled
    _, status = gripper_outputs(GripperGoal(1, "open"), finger=OPEN_WIDTH / 2)
    assert status.settled


def test_gripper_closes_with_its_force_limit():
    command, _ = gripper_outputs(GripperGoal(2, "close"), finger=0.0115)
    # Each finger is commanded force_limit / kp inside where it is: 15 N at kp 2000.
    assert command == pytest.approx(2 * 0.0115 - 2 * 15.0 / 2000.0)
    assert closing_command(0.001, 15.0, 2000.0) == 0.0


def test_gripper_says_whether_it_holds_something():
    _, on_handle = gripper_outputs(GripperGoal(2, "close"), finger=0.0115)  # stopped 20 mm apart
    _, on_nothing = gripper_outputs(GripperGoal(2, "close"), finger=0.0012)  # closed
    _, still_closing = gripper_outputs(GripperGoal(2, "close"), finger=0.0115, finger_speed=-0.05)
    assert on_handle.holding and on_handle.settled and on_handle.opening == pytest.approx(0.020)
    assert not on_nothing.holding and on_nothing.settled
    assert not still_closing.holding and not still_closing.settled


def test_ik_keeps_the_gripper_out_of_the_tube_where_perception_saw_it(scenario):
    tube = scenario.tube
    wall_y = tube.center_y + tube.inner_width / 2 + tube.wall_thickness / 2
    in_the_wall = ArmGoal(4, (tube.mouth_x + 0.10, wall_y, scenario.table.top_z + 0.03))
    over_the_wall = ArmGoal(5, (tube.mouth_x + 0.10, wall_y, scenario.table.top_z + 0.10))
    seen = PrimitiveStates(0.0, (DetectedObject.square_to_world("tube", "tube", Box2(*tube_footprint(tube)),
                                                                free_space=Box2(*tube_inner(tube))),))
    world, plant = MakeIkWorld(scenario)
    for goal, record, expected in ((in_the_wall, PrimitiveStates(), "moving"), (in_the_wall, seen, "failed"),
                                   (over_the_wall, seen, "moving")):
        controller = IkController(world, plant, scenario.right_arm_posture)
        simulator = Simulator(controller)
        context = simulator.get_mutable_context()
        controller.GetInputPort("baxter.state").FixValue(context, baxter_state(scenario))
        controller.GetInputPort("arm_goal").FixValue(context, goal)
        controller.GetInputPort("primitive_states").FixValue(context, record)
        simulator.AdvanceTo(0.01)
        assert controller.GetOutputPort("arm_status").Eval(context).state == expected
