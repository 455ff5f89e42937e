"""The messages between the systems: every port payload and every shared word, defined once.

Perception's record (the paper's `/pri_states`), the abstract state's literals, the planner's active action (the
paper's `/abs_action`), the translator's primitive goal, and the goals and statuses between the behaviours and the
controllers. The records are frozen dataclasses so that a Drake AbstractValue holding them can be shared and
copied safely.

Primitive states: every object has its own frame in the table plane, its pose in the world frame W, and the
rectangle of its footprint in that frame, whose corners are the paper's (X_min, Y_min, X_max, Y_max) when the
object lies square to W (section 4.2). A tool also carries its parts in its own frame: the handle's box and each
hook's box, with the end of the handle the hook is at and the side it sticks out to. The tube carries its inner
free space. The reach task's wall and zone are rectangles: their pose and extent. Frames and words are in
docs/conventions.md: a tool's +x runs along its handle to its back end (the end its hooks are nearer, "Tool
frame"), the tube's +x along its axis into it; "left" is +y of the frame.

The same words on the Prolog side are in prolog/vocabulary.pl; tests/systems/test_messages.py checks that the
two agree.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

# The vocabulary: kinds of objects, the words of hooks, cubes and plans.
# The reach task's wall is the low block against the cube, its zone the rectangle drawn on the table; unknown: a
# shape perception cannot place in a class.
OBJECT_KINDS = ("cube", "tube", "tool", "wall", "zone", "unknown")
SIDES = ("left", "right")  # a hook's side of its handle; the tube's wall a cube is against
OTHER_SIDE = {"left": "right", "right": "left"}
HOOK_ENDS = ("back", "front", "middle")
DEPTHS = ("shallow", "deep")  # the half of the tube a cube lies in
GRASPS = (1, 2)  # the end of a tool's handle the hand takes: 1 near its frame's -x end, 2 near its +x end
PLAN_STATUSES = ("waiting", "running", "complete", "failed", "no_plan")
CONTROLLER_STATES = ("idle", "running", "done", "failed")
ARM_STATES = ("idle", "moving", "arrived", "failed")
GRIPPER_COMMANDS = ("open", "close")
SERVO_STATES = ("idle", "servoing", "centred", "lost")


class Immutable:
    """A value that never changes once made (a frozen dataclass of numbers, strings, tuples and other such
    values). Drake's AbstractValue copies the Python value it holds whenever it copies a state or a cache entry;
    the copy of an immutable value is the value itself, so these copies cost nothing."""

    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self


@dataclass(frozen=True)
class Term(Immutable):
    """A Prolog compound term name(args...), or the atom name when it has no arguments: a literal of the abstract
    state, an action of a plan, a goal. systems/prolog_engine.py passes it to and from Prolog."""

    name: str
    args: tuple = ()

    def __str__(self) -> str:
        if not self.args:
            return self.name
        return f"{self.name}({', '.join(_text_of(a) for a in self.args)})"


def _text_of(value: object) -> str:
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_text_of(v) for v in value) + "]"
    return str(value)


# The world model's names of a tool's parts (prolog/world.pl): a handle object for each grasp, <tool>_grasp_<k>,
# and the hooks, <tool>_hook_<n> in the record's order.
def grasp_id(tool: str, grasp: int) -> str:
    """The handle object of `tool` in `grasp` (prolog/world.pl's grasp_name/3)."""
    if grasp not in GRASPS:
        raise ValueError(f"a grasp is one of {GRASPS}, got {grasp!r}")
    return f"{tool}_grasp_{grasp}"


def grasp_of(handle: str) -> tuple[str, int]:
    """The tool and the grasp a handle object names (the inverse of grasp_id)."""
    tool, marker, grasp = handle.rpartition("_grasp_")
    if not marker or not tool or grasp not in {str(g) for g in GRASPS}:
        raise ValueError(f"{handle!r} names no grasp of a tool (<tool>_grasp_<1|2>)")
    return tool, int(grasp)


def hook_id(tool: str, number: int) -> str:
    """The name of `tool`'s hook `number` (from 1, in the record's order)."""
    return f"{tool}_hook_{number}"


# ----------------------------------------------------------------------------------------------------------------
# Perception's record.

class PrimitiveStateError(ValueError):
    """A primitive state record that is malformed; the message names the field and the value."""


def _check_finite(owner: str, name: str, value: float) -> None:
    if not isinstance(value, int | float) or isinstance(value, bool) or not math.isfinite(value):
        raise PrimitiveStateError(f"{owner}.{name} must be a finite number, got {value!r}")


@dataclass(frozen=True)
class Box2(Immutable):
    """An axis-aligned rectangle in the table plane: its min and max corner points, metres in W."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float

    def __post_init__(self):
        for name in ("x_min", "y_min", "x_max", "y_max"):
            _check_finite("Box2", name, getattr(self, name))
        if not (self.x_min < self.x_max and self.y_min < self.y_max):
            raise PrimitiveStateError(
                f"Box2 needs x_min < x_max and y_min < y_max, got "
                f"({self.x_min}, {self.y_min}, {self.x_max}, {self.y_max})")

    @property
    def width_x(self) -> float:
        return self.x_max - self.x_min

    @property
    def width_y(self) -> float:
        return self.y_max - self.y_min

    @property
    def center(self) -> tuple[float, float]:
        return (0.5 * (self.x_min + self.x_max), 0.5 * (self.y_min + self.y_max))

    def corners(self) -> tuple[float, float, float, float]:
        return (self.x_min, self.y_min, self.x_max, self.y_max)


@dataclass(frozen=True)
class Pose2(Immutable):
    """A frame O in the table plane, X_WO: its origin (x, y) in W and its yaw (radians, counter-clockwise about
    W's z)."""

    x: float
    y: float
    yaw: float = 0.0

    def __post_init__(self):
        for name in ("x", "y", "yaw"):
            _check_finite("Pose2", name, getattr(self, name))

    def apply(self, points) -> np.ndarray:
        """Points of O (N x 2, or one point) in W."""
        p = np.asarray(points, dtype=float)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        rotated = p @ np.array([[c, s], [-s, c]])
        return rotated + (self.x, self.y)

    def inverse(self) -> Pose2:
        """X_OW."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2(-(c * self.x + s * self.y), s * self.x - c * self.y, -self.yaw)

    def compose(self, other: Pose2) -> Pose2:
        """X_WA.compose(X_AB) = X_WB."""
        x, y = self.apply((other.x, other.y))
        return Pose2(float(x), float(y), wrap_angle(self.yaw + other.yaw))


def wrap_angle(angle: float) -> float:
    """The angle in (-pi, pi]."""
    wrapped = math.remainder(angle, 2 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


def wrap_half_turn(angle: float) -> float:
    """The angle modulo half a turn, in (-pi/2, pi/2]: the turn to an axis, which has no direction."""
    wrapped = math.remainder(angle, math.pi)
    return math.pi / 2 if wrapped == -math.pi / 2 else wrapped


def box_corners(box: Box2) -> np.ndarray:
    """The four corners (4 x 2) of a box, counter-clockwise from its min corner."""
    return np.array([[box.x_min, box.y_min], [box.x_max, box.y_min], [box.x_max, box.y_max], [box.x_min, box.y_max]])


def bounding_box(points) -> Box2:
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    return Box2(float(p[:, 0].min()), float(p[:, 1].min()), float(p[:, 0].max()), float(p[:, 1].max()))


@dataclass(frozen=True)
class Hook(Immutable):
    """One hook of a tool: its box in the tool's own frame T, the end of the handle it is attached to (the third
    of the handle its centre is in: back = +x of T, front = -x, middle), and the side it points to (left = +y of
    T). Both are the tool's own, the same at any yaw: T is fixed to the tool's shape (DetectedObject)."""

    box: Box2
    end: str
    side: str

    def __post_init__(self):
        if not isinstance(self.box, Box2):
            raise PrimitiveStateError(f"Hook.box must be a Box2, got {self.box!r}")
        if self.end not in HOOK_ENDS:
            raise PrimitiveStateError(f"Hook.end must be one of {HOOK_ENDS}, got {self.end!r}")
        if self.side not in SIDES:
            raise PrimitiveStateError(f"Hook.side must be one of {SIDES}, got {self.side!r}")


@dataclass(frozen=True)
class DetectedObject(Immutable):
    """One detected object: its frame O in the table plane (`pose`, X_WO) and its footprint's rectangle in O
    (`extent`). Tools carry their `handle` and `hooks` (boxes in the tool's frame T); the tube its `free_space`
    (its inner floor, in the tube's frame); an unknown shape its `outline` (the footprint's polygon, in W). The
    frames of each kind are in docs/conventions.md.

    A tool's frame T is its shape's (docs/conventions.md, "Tool frame"): the origin at the handle's centre, +x
    along the handle to its back end, the end its hooks are nearer (their area-weighted mean further than a tenth
    of the handle's length from its centre); where they name no end (a stick, a middle hook), the end away from
    the robot in its first look and the end of its last estimate after that. So a tool turned on the table keeps
    its id, its hooks' ends and sides, and its ends; the tool in the gripper keeps its frame while the gripper
    turns it. Its front end is T's -x end, its back end its +x end (docs/conventions.md names the two grasps by
    them)."""

    kind: str
    id: str
    pose: Pose2
    extent: Box2
    handle: Box2 | None = None
    hooks: tuple[Hook, ...] = ()
    free_space: Box2 | None = None
    outline: tuple[tuple[float, float], ...] = ()

    def __post_init__(self):
        if self.kind not in OBJECT_KINDS:
            raise PrimitiveStateError(f"DetectedObject.kind must be one of {OBJECT_KINDS}, got {self.kind!r}")
        if not isinstance(self.id, str) or not self.id or not self.id.isidentifier() or self.id != self.id.lower():
            raise PrimitiveStateError(
                f"DetectedObject.id must be a lower-case identifier (it becomes a Prolog atom), got {self.id!r}")
        if not isinstance(self.pose, Pose2):
            raise PrimitiveStateError(f"DetectedObject.pose of {self.id} must be a Pose2, got {self.pose!r}")
        if not isinstance(self.extent, Box2):
            raise PrimitiveStateError(f"DetectedObject.extent of {self.id} must be a Box2, got {self.extent!r}")
        if self.kind == "tool":
            if not isinstance(self.handle, Box2):
                raise PrimitiveStateError(f"DetectedObject.handle of tool {self.id} must be a Box2, "
                                          f"got {self.handle!r}")
        elif self.handle is not None or self.hooks:
            raise PrimitiveStateError(f"DetectedObject {self.id} of kind {self.kind} cannot have a handle or hooks")
        if not isinstance(self.hooks, tuple) or not all(isinstance(h, Hook) for h in self.hooks):
            raise PrimitiveStateError(f"DetectedObject.hooks of {self.id} must be a tuple of Hook, got {self.hooks!r}")
        if self.free_space is not None and self.kind != "tube":
            raise PrimitiveStateError(f"DetectedObject {self.id} of kind {self.kind} cannot have a free_space")
        if self.kind == "tube" and not isinstance(self.free_space, Box2):
            raise PrimitiveStateError(f"DetectedObject.free_space of tube {self.id} must be a Box2, "
                                      f"got {self.free_space!r}")

    @classmethod
    def square_to_world(cls, kind: str, id: str, box: Box2, handle: Box2 | None = None,
                        hooks: tuple[Hook, ...] = (), free_space: Box2 | None = None) -> DetectedObject:
        """An object that lies square to W (yaw 0), from its boxes in W, the paper's corner points: its frame is at
        a tool's handle's centre, at the middle of the tube's mouth, or at the cube's centre."""
        if kind == "tool":
            origin = handle.center
        elif kind == "tube":
            origin = (box.x_min, box.center[1])
        else:
            origin = box.center

        def local(b: Box2) -> Box2:
            return Box2(b.x_min - origin[0], b.y_min - origin[1], b.x_max - origin[0], b.y_max - origin[1])

        return cls(kind, id, Pose2(*origin), local(box), handle=None if handle is None else local(handle),
                   hooks=tuple(Hook(local(h.box), h.end, h.side) for h in hooks),
                   free_space=None if free_space is None else local(free_space))

    def corners(self) -> np.ndarray:
        """The footprint's rectangle's four corners (4 x 2) in W."""
        return self.pose.apply(box_corners(self.extent))

    def world_box(self) -> Box2:
        """The axis-aligned box in W around the footprint."""
        return bounding_box(self.corners())

    def part_in_world(self, box: Box2) -> Box2:
        """The axis-aligned box in W around a box of the object's own frame (a handle, a hook, the free space)."""
        return bounding_box(self.pose.apply(box_corners(box)))

    def hook_at(self, hook: Hook) -> float:
        """Where a hook is along the handle: the distance of its centre from the handle's back end (+x of T)."""
        return self.handle.x_max - hook.box.center[0]


@dataclass(frozen=True)
class PrimitiveStates(Immutable):
    """Every object seen at one time. `valid` is False, with a `reason`, when perception cannot be trusted
    (for example too little light); then `objects` is empty rather than invented. `held_tool` is the tool in the
    gripper and `held_grasp` the grasp it is held in (GRASPS: 1 with the hand nearer the tool's -x end, 2 nearer
    its +x end), both None when the gripper holds nothing."""

    time: float = 0.0
    objects: tuple[DetectedObject, ...] = ()
    valid: bool = True
    reason: str = ""
    held_tool: str | None = field(default=None)
    held_grasp: int | None = None

    def __post_init__(self):
        if not isinstance(self.objects, tuple) or not all(isinstance(o, DetectedObject) for o in self.objects):
            raise PrimitiveStateError(f"PrimitiveStates.objects must be a tuple of DetectedObject, "
                                      f"got {self.objects!r}")
        ids = [o.id for o in self.objects]
        if len(set(ids)) != len(ids):
            raise PrimitiveStateError(f"PrimitiveStates.objects has duplicate ids: {sorted(ids)}")
        if not self.valid and self.objects:
            raise PrimitiveStateError("PrimitiveStates with valid=False must not carry objects")
        if not self.valid and not self.reason:
            raise PrimitiveStateError("PrimitiveStates with valid=False must give a reason")
        if self.held_tool is not None and self.held_tool not in ids:
            raise PrimitiveStateError(f"PrimitiveStates.held_tool {self.held_tool!r} is not among {ids}")
        if (self.held_tool is None) != (self.held_grasp is None) or (
                self.held_grasp is not None and self.held_grasp not in GRASPS):
            raise PrimitiveStateError(f"PrimitiveStates.held_grasp must be one of {GRASPS} when a tool is held and "
                                      f"None when none is, got {self.held_grasp!r} with held_tool {self.held_tool!r}")

    def of_kind(self, kind: str) -> tuple[DetectedObject, ...]:
        return tuple(o for o in self.objects if o.kind == kind)

    def by_id(self, object_id: str) -> DetectedObject:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(f"no object with id {object_id!r}; have {[o.id for o in self.objects]}")


# ----------------------------------------------------------------------------------------------------------------
# The planner's active action and the primitive layer's report on it.

@dataclass(frozen=True)
class ActiveAction(Immutable):
    """The action the primitive layer must perform now (the paper's /abs_action).

    `name` and `args` give the action ('' and () when none is active), `index` its place in `plan`,
    `step` the number of this activation (0 before any), `plan_status` one of PLAN_STATUSES and
    `reason` why there is no plan or why it failed. `hypothesis` is the tool_pose clause the plan was made with
    (a Prolog term of Terms and Vars; None before any plan), so that the solver places the tool by the same."""

    name: str = ""
    args: tuple[str, ...] = ()
    index: int = 0
    step: int = 0
    plan_status: str = "waiting"
    reason: str = ""
    plan: tuple[Term, ...] = ()
    hypothesis: object = None

    @property
    def term(self) -> Term:
        return Term(self.name, self.args)

    @property
    def tool(self) -> str:
        """The tool the action works with: every action of Table 1 takes it first (prolog/actions.pl)."""
        return self.args[0]

    @property
    def tool_use(self) -> ToolUse:
        """The arguments of a tool-use action, position_tool or pull_cube."""
        return ToolUse(*self.args)

    @property
    def grasp(self) -> int:
        """The grasp find_tool(Tool, Handle) and grip_tool(Tool, Handle) take the tool in: its Handle's."""
        return grasp_of(self.args[1])[1]


@dataclass(frozen=True)
class ToolUse(Immutable):
    """The arguments of the tool-use actions of Table 1, position_tool(Tool, Hook, Cube, Place) and
    pull_cube(Tool, Hook, Cube, Place): the held tool, the hook it is used by, the cube and the task's place (the
    tube, or the reach task's zone: systems/tasks.py)."""

    tool: str
    hook: str
    cube: str
    place: str


@dataclass(frozen=True)
class ControllerStatus(Immutable):
    """What the primitive layer reports about the activation `step` of the action named `action`:
    `state` is one of CONTROLLER_STATES; `message` explains a failure."""

    state: str = "idle"
    step: int = 0
    action: str = ""
    message: str = ""

    def __post_init__(self):
        if self.state not in CONTROLLER_STATES:
            raise ValueError(f"ControllerStatus.state must be one of {CONTROLLER_STATES}, got {self.state!r}")


@dataclass(frozen=True)
class PrimitiveGoal(Immutable):
    """The numeric goal of the active position_tool action, from the constraint solver.

    `step` is the ActiveAction.step it was computed for (0: no goal). When `solved`, the held tool's frame T
    must go to `tool_pose` (X_WT); `handle` is its handle's box in T; `dropped` lists the constraint literals the
    solver had to leave out. Otherwise `reason` says why there is no pose."""

    step: int = 0
    action: Term | None = None
    solved: bool = False
    tool_pose: Pose2 | None = None
    handle: Box2 | None = None
    dropped: tuple[Term, ...] = ()
    reason: str = "no tool-use action is active"


# ----------------------------------------------------------------------------------------------------------------
# Goals and statuses between the behaviours and the controllers.

@dataclass(frozen=True)
class ArmGoal(Immutable):
    """Where the gripper should go: to p_WG (metres, in W) pointing down, turned by `yaw` about W's z (radians):
    at yaw 0 its fingers close along W's y, across a handle along W's x; at yaw psi across a handle along
    (cos psi, sin psi) (systems/arm_kinematics.gripper_down). A new `goal_id` is a new goal; id 0 means "hold
    where you are"."""

    goal_id: int = 0
    p_WG: tuple[float, float, float] = (0.0, 0.0, 0.0)
    # Straight-line motion in Cartesian space (for moving a tool in the tube) or free joint-space motion.
    straight: bool = False
    speed_fraction: float = 0.4
    yaw: float = 0.0


@dataclass(frozen=True)
class ArmStatus(Immutable):
    """`state` is one of ARM_STATES; a failure gives the reason."""

    goal_id: int = 0
    state: str = "idle"
    reason: str = ""
    p_WG: tuple[float, float, float] = (0.0, 0.0, 0.0)  # where the gripper is, measured
    yaw: float = 0.0  # how it is turned about W's z, measured (as ArmGoal's yaw)


@dataclass(frozen=True)
class GripperGoal(Immutable):
    """`command` is one of GRIPPER_COMMANDS."""

    goal_id: int = 0
    command: str = "open"


@dataclass(frozen=True)
class GripperStatus(Immutable):
    goal_id: int = 0
    command: str = "open"
    settled: bool = False
    holding: bool = False
    opening: float = 0.0  # metres between the fingers, measured


@dataclass(frozen=True)
class ServoRequest(Immutable):
    """Centre the wrist camera's view of `tool` (a perception id) over the grasp point expected at
    `p_W_expected` (x, y in W, from the global view), the gripper turned along its handle; `yaw_expected` is
    the tool's yaw from the global view (which end of the handle is its front end, the grasp point's
    reference), `handle_length` its handle's length from the global view (the grasp point is measured from the
    back end when the gripper hides the front one; 0: unknown). A new `request_id` starts a new servoing."""

    request_id: int = 0
    tool: str = ""
    p_W_expected: tuple[float, float] = (0.0, 0.0)
    yaw_expected: float = 0.0
    handle_length: float = 0.0


@dataclass(frozen=True)
class ServoStatus(Immutable):
    """`state` is one of SERVO_STATES; lost gives the reason. `correction_id` counts the corrections;
    each asks the gripper to go to `target_xy` turned to `target_yaw` (ArmGoal's yaw, at the height it is at).
    `error` is the last measured distance (m, in the table plane) between the grasp point and the point under
    the gripper, as measured in the wrist image; `pixel_error` is that error in pixels; `yaw_error` the angle
    (radians) the gripper must turn to lie along the handle, modulo half a turn."""

    request_id: int = 0
    state: str = "idle"
    correction_id: int = 0
    target_xy: tuple[float, float] = (0.0, 0.0)
    error: float = float("nan")
    pixel_error: tuple[float, float] = (float("nan"), float("nan"))
    reason: str = ""
    target_yaw: float = 0.0
    yaw_error: float = float("nan")
