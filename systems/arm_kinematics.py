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

from systems.baxter_names import GRIPPER_FRAME, RIGHT_ARM_JOINTS

# How far from the seed the second attempt of an IK solve starts, radians on each arm joint.
RETRY_OFFSET = 1e-4

# The gripper pointing straight down with its fingers closing along W's y axis (across a handle along x).
R_WG_DOWN = RotationMatrix(RollPitchYaw(0.0, np.pi, 0.0))


@dataclass(frozen=True)
class IkResult:
    success: bool
    q: np.ndarray  # the right arm's 7 joint angles (the seed when unsuccessful)
    reason: str = ""


def right_arm_indices(plant: MultibodyPlant) -> list[int]:
    return [plant.GetJointByName(name).position_start() for name in RIGHT_ARM_JOINTS]


def solve_gripper_pose(plant: MultibodyPlant, q_full_seed: np.ndarray, X_WG: RigidTransform,
                       position_tolerance: float = 1e-4, angle_tolerance: float = 1e-3,
                       min_distance: float | None = None, plant_context=None) -> IkResult:
    """Right-arm joint angles that put the gripper frame at X_WG, all other joints held at the seed.
    With `min_distance`, the robot also keeps that clearance from the scene's collision geometry; then
    `plant_context` must be the plant's context inside a diagram that connects it to its SceneGraph."""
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
    prog.SetInitialGuess(q, q_full_seed)
    result = Solve(prog)
    if not result.is_success():
        # SNOPT now and then calls a goal next to the seed infeasible when it starts at the seed (seen lifting a
        # tool 2 cm: kInfeasibleConstraints, while a start 1e-4 rad away solves it); the goal and cost stay.
        guess = q_full_seed.copy()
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
