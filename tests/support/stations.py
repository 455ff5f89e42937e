"""Shared set-ups for the station tests: a scenario, IK goals over a tool, and commanded trajectories."""

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource, VectorLogSink
from pydrake.trajectories import PiecewisePolynomial

from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from diagrams.station import MakeStation, hold_posture
from systems.arm_kinematics import right_arm_indices, solve_gripper_down

DEFAULT_SCENARIO = MODELS_DIR / "scenarios" / "default.yaml"


def default_scenario(**overrides):
    return LoadScenario(DEFAULT_SCENARIO, overrides)


def gripper_goals(scenario, heights, x, y, yaw=0.0):
    """Right-arm joint angles with the gripper pointing down over (x, y) at each height above the table, turned by
    `yaw` (arm_kinematics.gripper_down), each solved from the previous one."""
    station = MakeStation(scenario)
    plant = station.GetSubsystemByName("plant")
    q_full = plant.GetPositions(plant.CreateDefaultContext())
    arm = right_arm_indices(plant)
    goals = []
    for height in heights:
        result = solve_gripper_down(plant, q_full, [x, y, scenario.table.top_z + height], yaw)
        assert result.success, result.reason
        q_full[arm] = result.q
        goals.append(result.q)
    return goals


def concatenate(segments):
    trajectory = segments[0]
    for segment in segments[1:]:
        trajectory.ConcatenateInTime(segment)
    return trajectory


def hold(q, t0, t1):
    q = np.asarray(q, float)
    return PiecewisePolynomial.CubicHermite([t0, t1], np.column_stack([q, q]), np.zeros((len(q), 2)))


def commanded_station(scenario, arm_trajectory, gripper_trajectory, log_period=0.01):
    """The station driven by a joint trajectory of the right arm ([q, qdot] from a TrajectorySource) and a
    gripper opening trajectory, with the plant's state logged."""
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario))
    arm = builder.AddSystem(TrajectorySource(arm_trajectory, output_derivative_order=1))
    gripper = builder.AddSystem(TrajectorySource(gripper_trajectory))
    builder.Connect(arm.get_output_port(), station.GetInputPort("right_arm.desired_state"))
    builder.Connect(gripper.get_output_port(), station.GetInputPort("gripper.position_command"))
    logger = builder.AddNamedSystem("state_log", VectorLogSink(station.GetOutputPort("plant.state").size(),
                                                                log_period))
    builder.Connect(station.GetOutputPort("plant.state"), logger.get_input_port())
    diagram = builder.Build()
    simulator = Simulator(diagram)
    return diagram, station, simulator


def displacements(station, simulator, names, until: float) -> dict[str, float]:
    """How far (m) each body of `names` moves from now until the simulated time `until`."""
    plant = station.GetSubsystemByName("plant")

    def positions():
        context = plant.GetMyContextFromRoot(simulator.get_context())
        return {n: plant.GetBodyByName(n).EvalPoseInWorld(context).translation().copy() for n in names}

    start = positions()
    simulator.AdvanceTo(until)
    return {n: float(np.linalg.norm(p - start[n])) for n, p in positions().items()}


def station_at_rest(scenario):
    """The station holding the scenario's postures, with inputs fixed."""
    station = MakeStation(scenario)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    hold_posture(station, context, scenario)
    return station, simulator
