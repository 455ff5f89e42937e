"""Physics of the station: posture holding, trajectory tracking, grasping, objects at rest, determinism."""

import numpy as np
import pytest
from pydrake.trajectories import PiecewisePolynomial

from diagrams.station import MakeStation, desired_state_map
from systems.arm_kinematics import joint_trajectory, right_arm_indices, right_arm_velocity_limits
from systems.baxter_names import FINGER_JOINTS, GRIPPER_FRAME, LEFT_ARM_JOINTS, RIGHT_ARM_JOINTS

from support.stations import (
    commanded_station,
    concatenate,
    default_scenario,
    displacements,
    gripper_goals,
    hold,
    station_at_rest,
)

GRASP_X, GRASP_Y = 0.55, -0.30  # over tool_a's handle, where the gripper takes it (tool_geometry)
OPEN = 0.04


def gripper_position(plant, plant_context, q_arm):
    plant.SetPositions(plant_context, np.concatenate([q_arm, plant.GetPositions(plant_context)[7:]]))
    return plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(plant_context).translation()


def test_right_arm_holds_a_posture_over_the_table_to_1mm():
    (q_reach,) = gripper_goals(default_scenario(), [0.10], GRASP_X, GRASP_Y)
    scenario = default_scenario(right_arm_posture=list(q_reach))
    station, simulator = station_at_rest(scenario)
    simulator.AdvanceTo(2.0)
    plant = station.GetSubsystemByName("plant")
    context = plant.GetMyContextFromRoot(simulator.get_context())
    q = plant.GetPositions(context)[right_arm_indices(plant)]
    scratch = plant.CreateDefaultContext()
    error = np.linalg.norm(gripper_position(plant, scratch, q) - gripper_position(plant, scratch, q_reach))
    assert error < 1e-3


def test_right_arm_tracks_a_joint_trajectory():
    scenario = default_scenario()
    (q_goal,) = gripper_goals(scenario, [0.15], GRASP_X, GRASP_Y)
    station = MakeStation(scenario)
    plant = station.GetSubsystemByName("plant")
    limits = right_arm_velocity_limits(plant)
    move = joint_trajectory(scenario.right_arm_posture, q_goal, limits, t_start=0.0)
    trajectory = concatenate([move, hold(q_goal, move.end_time(), move.end_time() + 1.0)])
    diagram, station, simulator = commanded_station(
        scenario, trajectory, PiecewisePolynomial(np.array([[0.0]])))
    simulator.AdvanceTo(trajectory.end_time())
    log = diagram.GetSubsystemByName("state_log").FindLog(simulator.get_context())
    arm = right_arm_indices(station.GetSubsystemByName("plant"))
    errors = [np.max(np.abs(log.data()[arm, k] - trajectory.value(t).ravel()))
              for k, t in enumerate(log.sample_times())]
    peak_speed = np.max(np.abs(log.data()[[plant.num_positions() + i for i in arm], :]), axis=1)
    assert max(errors) < 0.02  # rad, while moving
    assert errors[-1] < 1e-3  # at the goal
    assert np.all(peak_speed <= limits)


def test_gripper_takes_a_tool_lifts_it_5cm_and_holds_it_3s():
    base = default_scenario()
    q_above, q_grasp, q_lifted = gripper_goals(base, [0.10, 0.0065, 0.0565], GRASP_X, GRASP_Y)
    scenario = default_scenario(right_arm_posture=list(q_above), gripper_opening=OPEN)
    plant = MakeStation(scenario).GetSubsystemByName("plant")
    limits = right_arm_velocity_limits(plant)
    down = joint_trajectory(q_above, q_grasp, limits, t_start=0.5, speed_fraction=0.2)
    t_closed = down.end_time() + 1.0
    up = joint_trajectory(q_grasp, q_lifted, limits, t_start=t_closed, speed_fraction=0.2)
    t_hold = up.end_time() + 0.5
    arm = concatenate([hold(q_above, 0.0, 0.5), down, hold(q_grasp, down.end_time(), t_closed), up,
                       hold(q_lifted, up.end_time(), t_hold + 3.0)])
    gripper = PiecewisePolynomial.FirstOrderHold(
        [0.0, down.end_time(), down.end_time() + 0.3, arm.end_time()], np.array([[OPEN, OPEN, 0.0, 0.0]]))
    diagram, station, simulator = commanded_station(scenario, arm, gripper)
    plant = station.GetSubsystemByName("plant")
    context = plant.GetMyContextFromRoot(simulator.get_mutable_context())
    tool, hand = plant.GetBodyByName("tool_a"), plant.GetFrameByName(GRIPPER_FRAME)

    def p_GTool():
        return (hand.CalcPoseInWorld(context).inverse() @ tool.EvalPoseInWorld(context)).translation()

    simulator.AdvanceTo(t_hold)
    lifted = tool.EvalPoseInWorld(context).translation()[2] - scenario.table.top_z
    start = p_GTool()
    simulator.AdvanceTo(t_hold + 3.0)
    slip = np.linalg.norm(p_GTool() - start)
    assert lifted > 0.045
    assert slip < 2e-3


def test_cube_in_the_tube_and_tools_on_the_table_stay_put_for_5s():
    scenario = default_scenario()
    station, simulator = station_at_rest(scenario)
    names = ["cube", "tube"] + [t.name for t in scenario.tools]
    for name, moved in displacements(station, simulator, names, 5.0).items():
        assert moved < 1e-3, f"{name} moved {moved * 1000:.2f} mm"


def test_same_scenario_and_seed_give_a_bit_identical_state_log():
    scenario = default_scenario()
    (q_goal,) = gripper_goals(scenario, [0.12], GRASP_X, GRASP_Y)
    limits = np.full(7, 1.5)
    move = joint_trajectory(scenario.right_arm_posture, q_goal, limits)
    gripper = PiecewisePolynomial.FirstOrderHold([0.0, move.end_time()], np.array([[0.0, OPEN]]))
    logs = []
    for _ in range(2):
        diagram, _, simulator = commanded_station(scenario, move, gripper)
        simulator.AdvanceTo(1.0)
        logs.append(diagram.GetSubsystemByName("state_log").FindLog(simulator.get_context()).data().copy())
    assert logs[0].shape == logs[1].shape
    assert logs[0].tobytes() == logs[1].tobytes()


@pytest.mark.parametrize("port", ["right_arm.desired_state", "gripper.position_command"])
def test_station_exports_its_inputs(port):
    station = MakeStation(default_scenario())
    assert station.HasInputPort(port)


def test_desired_state_puts_the_right_arm_the_fingers_and_the_tucked_left_arm_in_actuator_order():
    scenario = default_scenario()
    plant = MakeStation(scenario).GetSubsystemByName("plant")
    baxter = plant.GetModelInstanceByName("baxter")
    D, y0 = desired_state_map(plant, baxter, scenario.left_arm_posture)
    right_q, right_v, opening = np.arange(1.0, 8.0), np.arange(11.0, 18.0), 0.03
    desired = D @ np.concatenate([right_q, right_v, [opening]]) + y0
    names = [plant.get_joint_actuator(i).joint().name() for i in plant.GetJointActuatorIndices(baxter)]
    q, v = dict(zip(names, desired[:len(names)], strict=True)), dict(zip(names, desired[len(names):], strict=True))
    assert [q[j] for j in RIGHT_ARM_JOINTS] == list(right_q) and [v[j] for j in RIGHT_ARM_JOINTS] == list(right_v)
    assert [q[j] for j in FINGER_JOINTS] == [opening / 2, -opening / 2]
    assert [q[j] for j in LEFT_ARM_JOINTS] == scenario.left_arm_posture
    assert not any(v[j] for j in LEFT_ARM_JOINTS + FINGER_JOINTS)
