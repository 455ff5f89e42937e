"""The small immutable records that the behaviour layer and the controllers pass through abstract ports."""

from dataclasses import dataclass


@dataclass(frozen=True)
class ArmGoal:
    """Where the gripper should go: straight to p_WG (metres, in W) pointing down, its fingers closing along
    W's y axis. A new `goal_id` is a new goal; id 0 means "hold where you are"."""

    goal_id: int = 0
    p_WG: tuple[float, float, float] = (0.0, 0.0, 0.0)
    # Straight-line motion in Cartesian space (for moving a tool in the tube) or free joint-space motion.
    straight: bool = False
    speed_fraction: float = 0.4


@dataclass(frozen=True)
class ArmStatus:
    """`state` is idle, moving, arrived or failed (with the reason)."""

    goal_id: int = 0
    state: str = "idle"
    reason: str = ""
    p_WG: tuple[float, float, float] = (0.0, 0.0, 0.0)  # where the gripper is, measured


@dataclass(frozen=True)
class GripperGoal:
    """`command` is open or close."""

    goal_id: int = 0
    command: str = "open"


@dataclass(frozen=True)
class GripperStatus:
    goal_id: int = 0
    command: str = "open"
    settled: bool = False
    holding: bool = False
    opening: float = 0.0  # metres between the fingers, measured


@dataclass(frozen=True)
class ServoRequest:
    """Centre the wrist camera's view of `tool` (a perception id) over the grasp point expected at
    `p_W_expected` (x, y in W, from the global view). A new `request_id` starts a new servoing."""

    request_id: int = 0
    tool: str = ""
    p_W_expected: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class ServoStatus:
    """`state` is idle, servoing, centred or lost (with the reason). `correction_id` counts the corrections;
    each asks the gripper to go to `target_xy` (at the height it is at). `error` is the last measured
    distance (m, in the table plane) between the grasp point and the point under the gripper, as measured
    in the wrist image; `pixel_error` is that error in pixels."""

    request_id: int = 0
    state: str = "idle"
    correction_id: int = 0
    target_xy: tuple[float, float] = (0.0, 0.0)
    error: float = float("nan")
    pixel_error: tuple[float, float] = (float("nan"), float("nan"))
    reason: str = ""
