"""IkController: moves Baxter's right gripper to a goal with Drake's InverseKinematics and a smooth joint
trajectory within the arm's velocity limits (Table 1's "IK solving").

A new goal is planned once, from where the arm is commanded to be: straight-line goals are cut into short Cartesian
steps, each solved from the previous one (so the gripper, and a tool it holds, travels along the line, turning
evenly on the way); free goals are one solve (arm_kinematics.solve_gripper_down). Each solve keeps the gripper
pointing down, turned by the goal's yaw, respects joint limits and keeps the robot clear of the table and of the
scene's fixture (the tube, or the reach task's wall), where perception last saw it. The gripper turns to a yaw the
least way that keeps the wrist joint within its limits (arm_kinematics.wrist_turn). A goal without a solution gives
a failed status with the reason, and the arm holds still: it never jumps.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import BasicVector, LeafSystem
from pydrake.trajectories import PiecewisePolynomial

from systems.arm_kinematics import (
    IkResult,
    gripper_down,
    gripper_yaw,
    joint_trajectory,
    right_arm_indices,
    right_arm_velocity_limits,
    solve_gripper_down,
    solve_gripper_pose,
    turned_wrist,
    wrist_turn,
)
from systems.baxter_names import BAXTER_JOINTS, FINGER_JOINTS, GRIPPER_FRAME
from systems.messages import ArmGoal, ArmStatus, Immutable, PrimitiveStates, wrap_angle

# Clearance kept between the robot and the table: small, since the fingers must reach a tool on it.
TABLE_CLEARANCE = 0.001
TURN_SPACING = np.radians(5.0)  # a straight move's steps turn the gripper at most this much each
STEP_JUMP = 0.5  # radians: a straight step that moves a joint further has left the arm's branch
BRANCH_RETRY_OFFSET = 1e-3  # radians added to (or taken from) every arm joint for other starts
ARRIVE_ANGLE = 0.02  # radians: the gripper has arrived when it is turned as the goal within this
# The fixtures an IK world may hold, each a body named as the kind of object perception reports it as, whose body
# frame is the object's frame on the table.
FIXTURES = ("tube", "wall")


@dataclass(frozen=True)
class ArmPlan(Immutable):
    goal_id: int
    trajectory: PiecewisePolynomial  # the right arm's 7 joint angles over time
    failed_reason: str = ""


def cartesian_steps(p_start: np.ndarray, p_goal: np.ndarray, spacing: float, min_count: int = 1) -> list[np.ndarray]:
    """Points every `spacing` metres (at most) along the segment, at least `min_count` of them, ending at the
    goal."""
    count = max(min_count, int(np.ceil(np.linalg.norm(p_goal - p_start) / spacing)))
    return [p_start + (p_goal - p_start) * (k / count) for k in range(1, count + 1)]


def through_waypoints(qs: list[np.ndarray], velocity_limits: np.ndarray, t_start: float,
                      speed_fraction: float) -> PiecewisePolynomial:
    """A trajectory through joint waypoints, at rest at both ends, each segment timed so that no joint
    exceeds `speed_fraction` of its limit."""
    segments = [joint_trajectory(qs[0], qs[1], velocity_limits, t_start, speed_fraction, min_duration=0.05)]
    if len(qs) == 2:
        return segments[0]
    times = [t_start]
    for a, b in zip(qs[:-1], qs[1:], strict=True):
        times.append(times[-1] + max(0.05, float(np.max(np.abs(b - a) / (speed_fraction * velocity_limits)))))
    return PiecewisePolynomial.CubicWithContinuousSecondDerivatives(
        times, np.column_stack(qs), np.zeros(len(qs[0])), np.zeros(len(qs[0])))


def joint_waypoints(plant, plant_context, q_full: np.ndarray, goal: ArmGoal,
                    spacing: float) -> tuple[list[np.ndarray], str]:
    """The right arm's joint waypoints from the configuration q_full (of `plant`, in `plant_context`, which must be
    a context in a diagram with the plant's SceneGraph) to `goal`, the first being where the arm is, and '' ; or
    no waypoints and the reason there is no solution. Straight goals are steps every `spacing` metres along the
    line (and every TURN_SPACING of the gripper's turn), each solved from the one before. q_full ends at the
    last solution."""
    arm = right_arm_indices(plant)
    qs = [q_full[arm].copy()]
    plant.SetPositions(plant_context, q_full)
    X_start = plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(plant_context)
    p_goal = np.asarray(goal.p_WG, float)
    if not goal.straight:
        result = solve_gripper_down(plant, q_full, p_goal, goal.yaw, min_distance=TABLE_CLEARANCE,
                                    plant_context=plant_context)
        if not result.success:
            return [], result.reason
        q_full[arm] = result.q
        return [*qs, result.q], ""
    yaw_start = gripper_yaw(X_start.rotation())
    turn = wrist_turn(plant, q_full, goal.yaw - yaw_start)
    targets = cartesian_steps(X_start.translation(), p_goal, spacing, int(np.ceil(abs(turn) / TURN_SPACING)))
    for k, p in enumerate(targets, start=1):
        yaw = yaw_start + turn * k / len(targets)
        result = _straight_step(plant, plant_context, q_full, RigidTransform(gripper_down(yaw), p),
                                turned_wrist(plant, q_full, turn / len(targets)))
        if not result.success:
            return [], result.reason
        q_full[arm] = result.q
        qs.append(result.q)
    return qs, ""


def _straight_step(plant, plant_context, q_full: np.ndarray, X_WG: RigidTransform, guess: np.ndarray) -> IkResult:
    """One step of a straight move: the solution next to q_full. SNOPT, started a hair away, now and then lands on
    the arm's other branch for the same gripper pose (seen lifting a tool at 44 degrees: the wrist flipped, 3.4 rad
    in one step, and the tool fell), or stops short (kSolverSpecificError, seen placing and pulling in a turned
    tube); such a step is solved again from other starts next to q_full."""
    arm = right_arm_indices(plant)
    nudged = [q_full.copy(), q_full.copy()]
    nudged[0][arm] += BRANCH_RETRY_OFFSET
    nudged[1][arm] -= BRANCH_RETRY_OFFSET
    failed = None
    for start in (guess, q_full, *nudged):
        result = solve_gripper_pose(plant, q_full, X_WG, min_distance=TABLE_CLEARANCE, plant_context=plant_context,
                                    initial_guess=start)
        if not result.success:
            failed = failed or result
        elif np.max(np.abs(result.q - q_full[arm])) <= STEP_JUMP:
            return result
    return failed or IkResult(False, q_full[arm].copy(), f"the arm would flip its wrist to put {GRIPPER_FRAME} at "
                              f"p_WG {np.round(X_WG.translation(), 4).tolist()} (every solution next to it is on the "
                              f"other branch)")


class IkController(LeafSystem):
    """Inputs `arm_goal` (ArmGoal), `baxter.state` and `primitive_states` (where the fixture is); outputs
    `right_arm.desired_state` and `arm_status`.

    `ik_world` is a diagram holding `plant` (Baxter and the fixed scene it must keep clear of) and its
    SceneGraph (diagrams.system_config.MakeIkWorld); `q_home` is the right arm's posture at the start."""

    def __init__(self, ik_world, plant, q_home, period: float = 0.05, step_spacing: float = 0.02,
                 arrive_tolerance: float = 0.005):
        super().__init__()
        self._use_ik_world(ik_world, plant)
        self._period = period
        self._spacing = step_spacing
        self._tolerance = arrive_tolerance
        self._goal = self.DeclareAbstractInputPort("arm_goal", AbstractValue.Make(ArmGoal()))
        self._state = self.DeclareVectorInputPort("baxter.state", 2 * len(BAXTER_JOINTS))
        self._seen = self.DeclareAbstractInputPort("primitive_states", AbstractValue.Make(PrimitiveStates()))
        self._plan = self.DeclareAbstractState(
            AbstractValue.Make(ArmPlan(0, self._hold(np.asarray(q_home, float), 0.0))))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, self._update)
        self.DeclareVectorOutputPort("right_arm.desired_state", 14, self._calc_desired,
                                     {self.time_ticket(), self.abstract_state_ticket(self._plan)})
        self.DeclareAbstractOutputPort("arm_status", lambda: AbstractValue.Make(ArmStatus()), self._calc_status)

    def _use_ik_world(self, ik_world, plant) -> None:
        self._ik_diagram = ik_world
        self._ik_context = ik_world.CreateDefaultContext()
        self._plant = plant
        self._plant_context = plant.GetMyMutableContextFromRoot(self._ik_context)
        self._arm = right_arm_indices(plant)
        self._baxter_rows = [plant.GetJointByName(name).position_start() for name in BAXTER_JOINTS]
        self._fingers = [plant.GetJointByName(name).position_start() for name in FINGER_JOINTS]
        self._velocity_limits = right_arm_velocity_limits(plant)
        self._gripper = plant.GetFrameByName(GRIPPER_FRAME)
        (self._fixture,) = (kind for kind in FIXTURES if plant.HasBodyNamed(kind))
        self._fixture_body = plant.GetBodyByName(self._fixture)
        self._q_default = plant.GetPositions(self._plant_context).copy()

    @staticmethod
    def _hold(q: np.ndarray, t: float) -> PiecewisePolynomial:
        return PiecewisePolynomial.ZeroOrderHold([t, t + 1.0], np.column_stack([q, q]))

    def _measured_q_full(self, context) -> np.ndarray:
        """The IK world's configuration: Baxter as measured, the fixture where perception saw it."""
        self._plant.SetPositions(self._plant_context, self._q_default)
        seen = self._seen.Eval(context).of_kind(self._fixture)
        if seen:
            X_WFixture = self._fixture_body.EvalPoseInWorld(self._plant_context)
            pose = seen[0].pose  # the tube's at the middle of its mouth, x along its axis; the wall's at its centre
            self._plant.SetFreeBodyPose(self._plant_context, self._fixture_body, RigidTransform(
                RotationMatrix.MakeZRotation(pose.yaw), [pose.x, pose.y, X_WFixture.translation()[2]]))
        q = self._plant.GetPositions(self._plant_context).copy()
        q[self._baxter_rows] = self._state.Eval(context)[:len(BAXTER_JOINTS)]
        # The model couples the fingers (a mimic joint), and inverse kinematics keeps that constraint: measured,
        # they are a micrometre off it when they squeeze a handle, which no arm posture can make good.
        left, right = self._fingers
        q[left] = (q[left] - q[right]) / 2
        q[right] = -q[left]
        return q

    def _commanded_q(self, plan: ArmPlan, t: float) -> np.ndarray:
        trajectory = plan.trajectory
        return trajectory.value(min(max(t, trajectory.start_time()), trajectory.end_time())).ravel()

    def _update(self, context, state) -> None:
        goal = self._goal.Eval(context)
        plan = context.get_abstract_state(self._plan).get_value()
        if goal.goal_id == plan.goal_id:
            return
        t = context.get_time()
        q_now = self._commanded_q(plan, t)
        q_full = self._measured_q_full(context)
        q_full[self._arm] = q_now
        state.get_mutable_abstract_state(self._plan).set_value(self._plan_goal(goal, q_full, t))

    def _plan_goal(self, goal: ArmGoal, q_full: np.ndarray, t: float) -> ArmPlan:
        q_start = q_full[self._arm].copy()
        if goal.goal_id == 0:
            return ArmPlan(0, self._hold(q_start, t))
        qs, reason = joint_waypoints(self._plant, self._plant_context, q_full, goal, self._spacing)
        if reason:
            return ArmPlan(goal.goal_id, self._hold(q_start, t), reason)
        return ArmPlan(goal.goal_id, through_waypoints(qs, self._velocity_limits, t, goal.speed_fraction))

    def _calc_desired(self, context, output: BasicVector) -> None:
        plan = context.get_abstract_state(self._plan).get_value()
        t = context.get_time()
        trajectory = plan.trajectory
        moving = trajectory.start_time() < t < trajectory.end_time()
        v = trajectory.EvalDerivative(t, 1).ravel() if moving else np.zeros(7)
        output.SetFromVector(np.concatenate([self._commanded_q(plan, t), v]))

    def _calc_status(self, context, output) -> None:
        plan = context.get_abstract_state(self._plan).get_value()
        q_full = self._measured_q_full(context)
        self._plant.SetPositions(self._plant_context, q_full)
        X_WG = self._gripper.CalcPoseInWorld(self._plant_context)
        p_WG = tuple(float(x) for x in X_WG.translation())
        yaw = gripper_yaw(X_WG.rotation())
        if plan.failed_reason:
            status = ArmStatus(plan.goal_id, "failed", plan.failed_reason, p_WG, yaw)
        elif plan.goal_id == 0:
            status = ArmStatus(0, "idle", "", p_WG, yaw)
        else:
            trajectory = plan.trajectory
            q_goal = trajectory.value(trajectory.end_time()).ravel()
            q_full[self._arm] = q_goal
            self._plant.SetPositions(self._plant_context, q_full)
            X_goal = self._gripper.CalcPoseInWorld(self._plant_context)
            done = (context.get_time() >= trajectory.end_time()
                    and np.linalg.norm(X_goal.translation() - p_WG) < self._tolerance
                    and abs(wrap_angle(gripper_yaw(X_goal.rotation()) - yaw)) < ARRIVE_ANGLE)
            status = ArmStatus(plan.goal_id, "arrived" if done else "moving", "", p_WG, yaw)
        output.set_value(status)
