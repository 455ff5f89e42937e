"""Inverse kinematics of Baxter's right arm and smooth joint trajectories within its velocity limits.

Plain functions on a MultibodyPlant that holds Baxter (with or without the scene), used by the IK controller,
the tests and the demonstrations.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import Solve
from pydrake.trajectories import PiecewisePolynomial

from systems.baxter_names import GRIPPER_FRAME, RIGHT_ARM_JOINTS, WRIST_JOINT
from systems.messages import wrap_angle

# How far from the seed the second attempt of an IK solve starts, radians on each arm joint.
RETRY_OFFSET = 1e-4
# A turn of the wrist is planned to leave the wrist joint this far inside its limits.
WRIST_MARGIN = 0.05

# The gripper pointing straight down with its fingers closing along W's y axis (across a handle along x).
R_WG_DOWN = RotationMatrix(RollPitchYaw(0.0, np.pi, 0.0))


def gripper_down(yaw: float = 0.0) -> RotationMatrix:
    """The gripper pointing straight down turned by `yaw` about W's z: its fingers close across a handle along
    (cos yaw, sin yaw); R_WG_DOWN at yaw 0."""
    return RotationMatrix.MakeZRotation(yaw) @ R_WG_DOWN


def gripper_yaw(R_WG: RotationMatrix) -> float:
    """The yaw of gripper_down that R_WG is nearest to, read from the direction the fingers close along (the
    gripper's y axis, level whenever the gripper points down)."""
    y = R_WG.matrix()[:, 1]
    return float(np.arctan2(-y[0], y[1]))


@dataclass(frozen=True)
class IkResult:
    success: bool
    q: np.ndarray  # the right arm's 7 joint angles (the seed when unsuccessful)
    reason: str = ""


def right_arm_indices(plant: MultibodyPlant) -> list[int]:
    return [plant.GetJointByName(name).position_start() for name in RIGHT_ARM_JOINTS]


def wrist_index(plant: MultibodyPlant) -> int:
    return plant.GetJointByName(WRIST_JOINT).position_start()


def turned_wrist(plant: MultibodyPlant, q_full: np.ndarray, turn: float) -> np.ndarray:
    """The configuration with the gripper, pointing down, turned by `turn` about W's z: the wrist joint, whose
    axis is the gripper's z (then W's -z), turned by -turn."""
    q = np.array(q_full, dtype=float)
    q[wrist_index(plant)] -= turn
    return q


def wrist_turn(plant: MultibodyPlant, q_full: np.ndarray, turn: float) -> float:
    """Of the turns about W's z that are `turn` modulo a whole turn, the least that keeps the wrist joint
    WRIST_MARGIN inside its limits, from the configuration q_full (the wrist joint turns by about -turn); the
    least turn if none does."""
    joint = plant.GetJointByName(WRIST_JOINT)
    low, high = joint.position_lower_limits()[0] + WRIST_MARGIN, joint.position_upper_limits()[0] - WRIST_MARGIN
    w2 = q_full[wrist_index(plant)]
    least = wrap_angle(turn)
    candidates = sorted((least + k * 2 * np.pi for k in (-1, 0, 1)), key=abs)
    return next((c for c in candidates if low <= w2 - c <= high), least)


def solve_gripper_down(plant: MultibodyPlant, q_full_seed: np.ndarray, p_WG, yaw: float,
                       min_distance: float | None = None, plant_context=None) -> IkResult:
    """Right-arm joint angles with the gripper pointing down at p_WG turned by `yaw` (gripper_down), from a
    seed that may be far (a free move). Solved in two steps: pointing down at yaw 0 first, then turned by the
    wrist from there. One solve from a far seed can end with the wrist on its other branch (the forearm rolled
    over and the wrist bent back), a long detour for the same gripper pose."""
    X_WG = RigidTransform(gripper_down(yaw), np.asarray(p_WG, dtype=float))
    unturned = solve_gripper_pose(plant, q_full_seed, RigidTransform(R_WG_DOWN, X_WG.translation()),
                                  min_distance=min_distance, plant_context=plant_context)
    if not unturned.success:  # (unturned, the gripper may touch what turned it clears)
        return solve_gripper_pose(plant, q_full_seed, X_WG, min_distance=min_distance, plant_context=plant_context)
    q = np.array(q_full_seed, dtype=float)
    q[right_arm_indices(plant)] = unturned.q
    guess = turned_wrist(plant, q, wrist_turn(plant, q, yaw))
    return solve_gripper_pose(plant, q_full_seed, X_WG, min_distance=min_distance, plant_context=plant_context,
                              initial_guess=guess)


def solve_gripper_pose(plant: MultibodyPlant, q_full_seed: np.ndarray, X_WG: RigidTransform,
                       position_tolerance: float = 1e-4, angle_tolerance: float = 1e-3,
                       min_distance: float | None = None, plant_context=None,
                       initial_guess: np.ndarray | None = None) -> IkResult:
    """Right-arm joint angles that put the gripper frame at X_WG, all other joints held at the seed, as near the
    seed as they can be. With `min_distance`, the robot also keeps that clearance from the scene's collision
    geometry; then `plant_context` must be the plant's context inside a diagram that connects it to its
    SceneGraph. The solver starts from `initial_guess` (a whole configuration; None: the seed)."""
    arm = right_arm_indices(plant)
    if plant_context is None:
        ik = InverseKinematics(plant, with_joint_limits=True)
    else:
        ik = InverseKinematics(plant, plant_context, with_joint_limits=True)
    q = ik.q()
    prog = ik.get_mutable_prog()
    gripper = plant.GetFrameByName(GRIPPER_FRAME)
    p = X_WG.translation()
    ik.AddPositionConstraint(gripper, [0, 0, 0], plant.world_frame(),
                             p - position_tolerance, p + position_tolerance)
    ik.AddOrientationConstraint(plant.world_frame(), X_WG.rotation(), gripper, RotationMatrix(), angle_tolerance)
    fixed = [i for i in range(plant.num_positions()) if i not in arm]
    prog.AddBoundingBoxConstraint(q_full_seed[fixed], q_full_seed[fixed], q[fixed])
    if min_distance is not None:
        ik.AddMinimumDistanceLowerBoundConstraint(min_distance)
    # Stay close to the seed, so that consecutive goals give short, smooth motions.
    prog.AddQuadraticErrorCost(np.eye(len(arm)), q_full_seed[arm], q[arm])
    start = q_full_seed if initial_guess is None else np.asarray(initial_guess, dtype=float)
    prog.SetInitialGuess(q, start)
    result = Solve(prog)
    if not result.is_success():
        # SNOPT now and then calls a goal next to the seed infeasible when it starts at the seed (seen lifting a
        # tool 2 cm: kInfeasibleConstraints, while a start 1e-4 rad away solves it); the goal and cost stay.
        guess = start.copy()
        guess[arm] += RETRY_OFFSET
        result = Solve(prog, guess)
    if not result.is_success():
        return IkResult(False, q_full_seed[arm].copy(),
                        f"no joint angles put {GRIPPER_FRAME} at p_WG {np.round(p, 4).tolist()} "
                        f"({result.get_solver_id().name()}: {result.get_solution_result().name})")
    return IkResult(True, result.GetSolution(q)[arm])


def joint_trajectory(q_start: np.ndarray, q_goal: np.ndarray, velocity_limits: np.ndarray, t_start: float = 0.0,
                     speed_fraction: float = 0.5, min_duration: float = 0.5) -> PiecewisePolynomial:
    """A cubic from rest to rest whose peak joint speed is `speed_fraction` of each joint's limit."""
    q_start, q_goal = np.asarray(q_start, float), np.asarray(q_goal, float)
    # A rest-to-rest cubic peaks at 1.5 * distance / duration.
    duration = max(min_duration, float(np.max(1.5 * np.abs(q_goal - q_start) / (speed_fraction * velocity_limits))))
    zeros = np.zeros_like(q_start)
    return PiecewisePolynomial.CubicHermite([t_start, t_start + duration], np.column_stack([q_start, q_goal]),
                                            np.column_stack([zeros, zeros]))


def right_arm_velocity_limits(plant: MultibodyPlant) -> np.ndarray:
    return np.array([plant.GetJointByName(name).velocity_upper_limits()[0] for name in RIGHT_ARM_JOINTS])
