"""Behaviours: the primitive layer's dispatch. The active action from the planner selects the controllers that
carry it out (Table 1's technique column) and the goals they get:

  find_tool(T, H)         IK to above the grasp point of T in the grasp of its handle object H (known, from the
                          global view), the gripper turned along T's handle (tool_geometry.grasp_pose, by the
                          yaw of the task's place), visual
                          servoing over it with the wrist camera (position and yaw), then straight down to take it
  grip_tool(T)            close the gripper; done when it holds something
  position_tool(T, ...)   the constraint solver's goal (the translator's primitive_goal, X_WT, where the held
                          tool's frame must go): lift, carry the tool over its target turning it to the target's
                          yaw, lower it into the tube, then still until the global camera's next look. The
                          gripper goes where it must for the tool to get there: X_WG_target = X_WT_target X_TG,
                          X_TG from where perception sees the held tool
  pull_cube(T, ...)       IK straight back along the place's axis (the tube's; the reach task's zone's), turned as
                          it is: in the tube task until the tool's back end, and so the cube in front of its hook,
                          is past the tube's mouth; in the reach task until the cube, dragged before the hook, is
                          at the zone's centre (`pull_until`); in the reach task the tool is then lifted and drawn
                          back until it is clear of the zone (`clear_margin`: the arm and the tool over the cube hide
                          it from the global camera); then still until the global camera's next look, so that
                          perception sees the cube where the pull left it before anything moves again
  move_tool_away(T, C)    IK straight up, out of the tube
  ungrip_tool(T)          open the gripper

Poses of the gripper in the table plane are Pose2(x, y, yaw) with ArmGoal's yaw: the handle it holds runs along
the gripper's +x.

Each action runs as a few phases; the controllers' statuses move it on, and the result is reported to the
planner as a ControllerStatus for the action's `step`. The whole update is `next_behaviour`, a plain function.
Outputs come from the state only, which breaks the loops through the controllers and the planner.
"""

import math
from collections.abc import Collection
from dataclasses import dataclass, replace

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from systems.action_kinds import action_kinds
from systems.messages import (
    ActiveAction,
    ArmGoal,
    ArmStatus,
    ControllerStatus,
    GripperGoal,
    GripperStatus,
    Immutable,
    Pose2,
    PrimitiveGoal,
    PrimitiveStates,
    ServoRequest,
    ServoStatus,
)
from systems.tasks import task_place
from systems.tool_geometry import grasp_pose, in_grasp

BEHAVIOUR_PERIOD = 0.05  # seconds between two updates


@dataclass(frozen=True)
class BehaviourSettings:
    """Heights are of the gripper frame above the table top (metres). `task` is the task the actions are of
    (systems/tasks.py): its place (the tube, the reach task's zone) is what the tools are turned and pulled
    along."""

    task: str = "tube"
    table_z: float = -0.18
    hover_height: float = 0.25  # where the wrist camera looks down on a tool
    grasp_height: float = 0.0065  # fingertips 3 mm above the table, around a 15 mm handle
    transport_height: float = 0.1065  # the tool's bottom 10 cm up: above the tube's walls
    place_height: float = 0.0145  # the tool's bottom 2 mm above the tube's floor plate
    pull_until: str = "tool_past"  # tool_past: the tool's back end pull_margin past the place's origin (the
    # tube's mouth); cube_at: the cube's centre at the place's origin (the reach task's zone's centre)
    pull_margin: float = 0.02  # pull until the tool's back end is this far past the mouth
    # After the pull, lift the tool and draw it back until its back end is this far before the place's near edge
    # (None: leave it where the pull ends, as in the tube, whose mouth the global camera sees past the tool).
    clear_margin: float | None = None
    look_period: float = 0.5  # seconds between the global camera's looks (at 0, look_period, ...)
    settle_time: float = 0.15  # seconds the arm takes to come still once it has arrived (seen: 0.2 after a pull)
    # Peak joint speeds of the moves as fractions of the joint limits: fast where the arm moves free of the
    # scene, slow where the gripper or the tool comes to what it touches.
    reach_speed_fraction: float = 0.8  # from anywhere to hover over a tool
    descend_speed_fraction: float = 0.4  # straight down around the handle
    lift_speed_fraction: float = 0.4  # straight up, holding the tool: off the table, out of the tube
    carry_speed_fraction: float = 0.25
    lower_speed_fraction: float = 0.2  # into the tube
    servo_speed_fraction: float = 0.2
    pull_speed_fraction: float = 0.15


@dataclass(frozen=True)
class BehaviourState(Immutable):
    step: int = 0
    action: str = ""
    phase: str = "idle"
    next_id: int = 1
    arm_goal: ArmGoal = ArmGoal()
    gripper_goal: GripperGoal = GripperGoal(0, "open")
    servo_request: ServoRequest = ServoRequest()
    report: ControllerStatus = ControllerStatus()
    target: Pose2 = Pose2(0.0, 0.0)  # where the gripper is to go in the table plane
    servo_corrections: int = 0
    still_until: float = 0.0  # the time the arm holds still until


@dataclass(frozen=True)
class Observations:
    """What the behaviours read at one update."""

    active: ActiveAction
    states: PrimitiveStates
    goal: PrimitiveGoal
    arm: ArmStatus
    gripper: GripperStatus
    servo: ServoStatus
    time: float = 0.0


def _report(state: BehaviourState, status: str, message: str = "") -> BehaviourState:
    return replace(state, report=ControllerStatus(status, state.step, state.action, message))


def _fail(state: BehaviourState, message: str) -> BehaviourState:
    return replace(_report(state, "failed", message), phase="failed")


def _done(state: BehaviourState) -> BehaviourState:
    return replace(_report(state, "done"), phase="done")


def _move(state: BehaviourState, pose: Pose2, z: float, phase: str, speed: float,
          straight: bool = True) -> BehaviourState:
    """The gripper to `pose` in the table plane at height z (in W)."""
    goal = ArmGoal(state.next_id, (pose.x, pose.y, float(z)), straight, speed, pose.yaw)
    return replace(state, arm_goal=goal, next_id=state.next_id + 1, phase=phase)


def gripper_pose(arm: ArmStatus) -> Pose2:
    """Where the gripper is in the table plane, measured."""
    return Pose2(arm.p_WG[0], arm.p_WG[1], arm.yaw)


def placed_gripper_pose(X_WT: Pose2, X_WT_target: Pose2, X_WG: Pose2) -> Pose2:
    """Where the gripper must go for the tool it holds (at X_WT, the gripper at X_WG) to be at X_WT_target: the
    tool moves with the gripper, X_WG_target = X_WT_target X_TG."""
    return X_WT_target.compose(X_WT.inverse().compose(X_WG))


def pull_distance(tool, cube, place, settings: BehaviourSettings) -> float:
    """How far the pull goes along the place's axis (`settings.pull_until`): until the tool's back end (the far end
    of its footprint in the place's frame) is pull_margin past the place's origin, or until the cube's centre is at
    it. (The hook behind the cube brings the cube before it.)"""
    if settings.pull_until == "cube_at":
        return float(place.pose.inverse().apply((cube.pose.x, cube.pose.y))[0])
    return float(place.pose.inverse().apply(tool.corners())[:, 0].max()) + settings.pull_margin


def clear_distance(tool, place, settings: BehaviourSettings) -> float:
    """How far back along the place's axis the tool goes after the pull to be clear of the place: until its back end
    is clear_margin before the place's near edge (its footprint's least x in its frame)."""
    back_end = float(place.pose.inverse().apply(tool.corners())[:, 0].max())
    return back_end - place.extent.x_min + settings.clear_margin


def pulled_gripper_pose(place, X_WG: Pose2, distance: float) -> Pose2:
    """Where the gripper goes to pull the tool it holds towards the robot: `distance` straight back along the
    place's axis, turned as it is."""
    pulled = Pose2(X_WG.x, X_WG.y, place.pose.yaw).compose(Pose2(-distance, 0.0))
    return Pose2(pulled.x, pulled.y, X_WG.yaw)


def _grip(state: BehaviourState, command: str, phase: str) -> BehaviourState:
    return replace(state, gripper_goal=GripperGoal(state.next_id, command), next_id=state.next_id + 1, phase=phase)


def _arrived(state: BehaviourState, arm: ArmStatus) -> bool:
    return arm.goal_id == state.arm_goal.goal_id and arm.state == "arrived"


def _arm_failed(state: BehaviourState, arm: ArmStatus) -> bool:
    return arm.goal_id == state.arm_goal.goal_id and arm.state == "failed"


def _settled(state: BehaviourState, gripper: GripperStatus) -> bool:
    """The gripper has finished carrying out the last gripper goal."""
    return gripper.goal_id == state.gripper_goal.goal_id and gripper.settled


def _holding_lost(state: BehaviourState, gripper: GripperStatus) -> bool:
    return _settled(state, gripper) and gripper.command == "close" and not gripper.holding


def _observe(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    """The arm holds still until the global camera's first look after it has come still (settle_time after it
    arrived) has been recorded (a behaviour period after it): the tool actions end when perception has seen where
    they left the tool and the cube, for the planner and for a learner watching."""
    next_look = (math.floor((o.time + s.settle_time) / s.look_period + 1e-9) + 1) * s.look_period
    return replace(state, phase="observing", still_until=next_look + BEHAVIOUR_PERIOD)


def _observed(state: BehaviourState, o: Observations) -> BehaviourState:
    return _done(state) if state.phase == "observing" and o.time >= state.still_until - 1e-9 else state


def _find_tool(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    tool_id = o.active.tool
    tool = {t.id: t for t in o.states.of_kind("tool")}.get(tool_id)
    if state.phase in ("start", "to_hover") and tool is None:
        return _fail(state, f"perception does not see tool {tool_id}")
    grasp = o.active.grasp
    if state.phase == "start":
        places = o.states.of_kind(task_place(s.task))
        target = grasp_pose(tool, places[0].pose.yaw if places else 0.0, grasp)
        state = _grip(replace(state, target=target), "open", "start")
        return _move(state, target, s.table_z + s.hover_height, "to_hover", s.reach_speed_fraction, straight=False)
    if state.phase == "to_hover" and _arrived(state, o.arm):
        # The servo measures the grasp point from the end the hand takes: the grasp frame's front end.
        held = in_grasp(tool, grasp)
        request = ServoRequest(state.next_id, tool_id, (state.target.x, state.target.y), held.pose.yaw,
                               held.handle.width_x)
        return replace(state, servo_request=request, next_id=state.next_id + 1, phase="servo", servo_corrections=0)
    if state.phase == "servo" and o.servo.request_id == state.servo_request.request_id:
        if o.servo.state == "lost":
            return _fail(state, f"visual servoing lost tool {tool_id}: {o.servo.reason}")
        if o.servo.state == "centred":
            return _move(state, gripper_pose(o.arm), s.table_z + s.grasp_height, "descend", s.descend_speed_fraction)
        if o.servo.correction_id > state.servo_corrections:
            state = replace(state, servo_corrections=o.servo.correction_id)
            correction = Pose2(*o.servo.target_xy, o.servo.target_yaw)
            return _move(state, correction, s.table_z + s.hover_height, "servo", s.servo_speed_fraction)
    if state.phase == "descend" and _arrived(state, o.arm):
        return _done(state)
    return state


def _grip_tool(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    if state.phase == "start":
        return _grip(state, "close", "closing")
    gripper = o.gripper
    if state.phase == "closing" and _settled(state, gripper):
        if gripper.holding:
            return _done(state)
        return _fail(state, f"the gripper closed on nothing (opening {gripper.opening:.4f} m)")
    return state


def _position_tool(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    if state.phase == "start":
        if o.goal.step != o.active.step:
            return state  # the translator has not solved for this activation yet
        if not o.goal.solved:
            return _fail(state, f"no pose for the tool: {o.goal.reason}")
        try:
            tool = o.states.by_id(o.active.tool)
        except KeyError as error:
            return _fail(state, f"perception lost the tool: {error}")
        here = gripper_pose(o.arm)
        state = replace(state, target=placed_gripper_pose(tool.pose, o.goal.tool_pose, here))
        return _move(state, here, s.table_z + s.transport_height, "lift", s.lift_speed_fraction)
    if state.phase == "lift" and _arrived(state, o.arm):
        return _move(state, state.target, s.table_z + s.transport_height, "carry", s.carry_speed_fraction)
    if state.phase == "carry" and _arrived(state, o.arm):
        return _move(state, state.target, s.table_z + s.place_height, "lower", s.lower_speed_fraction)
    if state.phase == "lower" and _arrived(state, o.arm):
        return _observe(state, o, s)
    return _observed(state, o)


def _pull_cube(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    if state.phase == "start":
        use = o.active.tool_use
        try:
            tool, cube, place = (o.states.by_id(i) for i in (use.tool, use.cube, use.place))
        except KeyError as error:
            return _fail(state, f"perception lost an object of the pull: {error}")
        # (The tool's place comes from the grasp, which the arm does not hide; the tube's, from the global camera.)
        pulled = pulled_gripper_pose(place, gripper_pose(o.arm), pull_distance(tool, cube, place, s))
        return _move(state, pulled, o.arm.p_WG[2], "pulling", s.pull_speed_fraction)
    if state.phase == "pulling" and _arrived(state, o.arm) and s.clear_margin is not None:
        return _move(state, gripper_pose(o.arm), s.table_z + s.transport_height, "lifting", s.lift_speed_fraction)
    if state.phase == "lifting" and _arrived(state, o.arm):
        use = o.active.tool_use
        try:
            tool, place = o.states.by_id(use.tool), o.states.by_id(use.place)
        except KeyError as error:
            return _fail(state, f"perception lost an object of the pull: {error}")
        cleared = pulled_gripper_pose(place, gripper_pose(o.arm), clear_distance(tool, place, s))
        return _move(state, cleared, o.arm.p_WG[2], "clearing", s.carry_speed_fraction)
    if state.phase in ("pulling", "clearing") and _arrived(state, o.arm):
        return _observe(state, o, s)
    return _observed(state, o)


def _move_tool_away(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    if state.phase == "start":
        return _move(state, gripper_pose(o.arm), s.table_z + s.transport_height, "lifting", s.lift_speed_fraction)
    if state.phase == "lifting" and _arrived(state, o.arm):
        return _done(state)
    return state


def _ungrip_tool(state: BehaviourState, o: Observations, s: BehaviourSettings) -> BehaviourState:
    if state.phase == "start":
        return _grip(state, "open", "opening")
    if state.phase == "opening" and _settled(state, o.gripper):
        return _done(state)
    return state


BEHAVIOURS = {"find_tool": _find_tool, "grip_tool": _grip_tool, "position_tool": _position_tool,
              "pull_cube": _pull_cube, "move_tool_away": _move_tool_away, "ungrip_tool": _ungrip_tool}


def next_behaviour(state: BehaviourState, o: Observations, settings: BehaviourSettings,
                   holding: Collection[str]) -> BehaviourState:
    """One update of the dispatch; `holding` names the actions during which the gripper must keep holding the
    tool (systems/action_kinds.py: read off the action models)."""
    active = o.active
    if active.plan_status != "running":
        return state
    if active.step != state.step:
        if active.name not in BEHAVIOURS:
            return _fail(replace(state, step=active.step, action=active.name),
                         f"no behaviour is linked to action {active.name}")
        state = _report(replace(state, step=active.step, action=active.name, phase="start"), "running")
    if state.phase in ("done", "failed"):
        return state
    if _arm_failed(state, o.arm):
        return _fail(state, f"inverse kinematics: {o.arm.reason}")
    if state.action in holding and _holding_lost(state, o.gripper):
        return _fail(state, f"the tool was dropped (opening {o.gripper.opening:.4f} m)")
    return BEHAVIOURS[state.action](state, o, settings)


class Behaviours(LeafSystem):
    """Inputs `active_action`, `primitive_states`, `primitive_goal`, `arm_status`, `gripper_status`,
    `servo_status`; outputs `arm_goal`, `gripper_goal`, `servo_request` and `controller_status`."""

    def __init__(self, settings: BehaviourSettings, period: float = BEHAVIOUR_PERIOD):
        super().__init__()
        self._settings = settings
        self._holding = action_kinds(settings.task).holding
        inputs = {"active_action": ActiveAction(), "primitive_states": PrimitiveStates(),
                  "primitive_goal": PrimitiveGoal(), "arm_status": ArmStatus(), "gripper_status": GripperStatus(),
                  "servo_status": ServoStatus()}
        self._inputs = {name: self.DeclareAbstractInputPort(name, AbstractValue.Make(value))
                        for name, value in inputs.items()}
        self._state = self.DeclareAbstractState(AbstractValue.Make(BehaviourState()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, self._update)
        ticket = {self.abstract_state_ticket(self._state)}
        for name, field, default in (("arm_goal", "arm_goal", ArmGoal()), ("gripper_goal", "gripper_goal",
                                                                          GripperGoal(0, "open")),
                                     ("servo_request", "servo_request", ServoRequest()),
                                     ("controller_status", "report", ControllerStatus())):
            self.DeclareAbstractOutputPort(name, lambda default=default: AbstractValue.Make(default),
                                           self._copier(field), ticket)

    def _copier(self, field: str):
        def calc(context, output):
            output.set_value(getattr(context.get_abstract_state(self._state).get_value(), field))
        return calc

    def _update(self, context, state) -> None:
        read = {name: port.Eval(context) for name, port in self._inputs.items()}
        observations = Observations(read["active_action"], read["primitive_states"], read["primitive_goal"],
                                    read["arm_status"], read["gripper_status"], read["servo_status"],
                                    context.get_time())
        current = context.get_abstract_state(self._state).get_value()
        updated = next_behaviour(current, observations, self._settings, self._holding)
        state.get_mutable_abstract_state(self._state).set_value(updated)

