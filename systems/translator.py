"""The translator (the paper's /translator node, section 4.1): primitive states in, abstract state and
primitive goal out.

`abstract_state_of(task, states)` passes perception's record to the Prolog world model (prolog/world.pl) as one
world term and returns the ground literals of the task (systems/tasks.py) that hold, as a sorted tuple of `Term`s,
e.g. Term('attached_side', ('tool_1_handle', 'tool_1_hook_1', 'left')). `primitive_goal_of(task, states, action)`
runs the constraint solver (prolog/solver.pl) for the active position_tool action, with the tool_pose hypothesis
its plan was made with, and returns where the held tool's frame must go: the solver's pose in the frame of the
task's place (the tube's, the reach task's zone's) turned into W. `Translator` is the Drake system around both;
its outputs are computed in output callbacks from its inputs, so it has direct feedthrough and the planner's
discrete state breaks the translator -> planner -> translator cycle.
"""

from __future__ import annotations

import math

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from systems.baxter_names import FINGERTIP_OVERLAP, GRIPPER_MAX_OPENING
from systems.messages import ActiveAction, Box2, DetectedObject, Pose2, PrimitiveGoal, PrimitiveStates, Term
from systems.prolog_engine import PrologEngine, Var, engine
from systems.tasks import check_task

ABSTRACT_LAYER_FILES = ("world", "actions", "solver")
POSITION_ACTION = "position_tool"
# The gripper the world model judges graspable/1 by: its joints' full opening and the fingertips' overlap, the
# gap between the fingertips being the difference (metres).
BAXTER_GRIPPER = (GRIPPER_MAX_OPENING, FINGERTIP_OVERLAP)


def abstract_layer() -> PrologEngine:
    """The process's Prolog engine with the world model, the action models and the solver loaded."""
    prolog = engine()
    for name in ABSTRACT_LAYER_FILES:
        prolog.load_project_file(name)
    return prolog


def _box(box: Box2) -> Term:
    return Term("box", (box.x_min, box.y_min, box.x_max, box.y_max))


def _pose(pose: Pose2) -> Term:
    return Term("pose", (pose.x, pose.y, pose.yaw))


def object_term(obj: DetectedObject) -> Term | None:
    """The world model's term for one detected object, its boxes in its own frame (see prolog/world.pl); None
    for an unknown shape, which has no literals. Hooks go as boxes: the world model derives their end and side
    from the geometry."""
    if obj.kind == "cube":
        return Term("cube", (obj.id, _pose(obj.pose), _box(obj.extent)))
    if obj.kind == "tube":
        return Term("tube", (obj.id, _pose(obj.pose), _box(obj.extent), _box(obj.free_space)))
    if obj.kind in ("wall", "zone"):
        return Term(obj.kind, (obj.id, _pose(obj.pose), _box(obj.extent)))
    if obj.kind == "tool":
        return Term("tool", (obj.id, _pose(obj.pose), _box(obj.handle), [_box(hook.box) for hook in obj.hooks]))
    return None


def world_term(states: PrimitiveStates, gripper: tuple[float, float] = BAXTER_GRIPPER) -> Term:
    """world(Objects, HeldTools, gripper(MaxOpening, Margin)) of prolog/world.pl for the record: HeldTools
    [held(Tool, Grasp)] or []."""
    objects = [term for term in map(object_term, states.objects) if term is not None]
    held = [Term("held", (states.held_tool, states.held_grasp))] if states.held_tool is not None else []
    return Term("world", (objects, held, Term("gripper", gripper)))


def _checked_record(states: object) -> PrimitiveStates:
    if not isinstance(states, PrimitiveStates):
        raise TypeError(f"primitive_states must be a PrimitiveStates record, got {type(states).__name__}: "
                        f"{states!r:.200}")
    return states


def literal_of(value: object) -> Term:
    """A ground literal returned by Prolog (an atom or a compound of atoms) as a Term."""
    term = value if isinstance(value, Term) else Term(value) if isinstance(value, str) else None
    if term is None or not all(isinstance(arg, str) for arg in term.args):
        raise TypeError(f"not a ground literal of atoms: {value!r}")
    return term


def abstract_state_of(task: str, states: PrimitiveStates,
                      gripper: tuple[float, float] = BAXTER_GRIPPER) -> tuple[Term, ...]:
    """Every ground literal of `task` that holds in the record, sorted by name then arguments. An invalid record
    (perception cannot be trusted) gives the empty state."""
    states = _checked_record(states)
    if not states.valid:
        return ()
    return abstract_layer().literals("world:abstract_state", check_task(task), world_term(states, gripper))


def primitive_goal_of(task: str, states: PrimitiveStates, action: ActiveAction,
                      gripper: tuple[float, float] = BAXTER_GRIPPER) -> PrimitiveGoal:
    """The solver's pose for `action` of `task` when it is a running position_tool, else an unsolved goal. The
    solver uses the tool_pose hypothesis the action carries, the one its plan was made with."""
    states = _checked_record(states)
    if not isinstance(action, ActiveAction):
        raise TypeError(f"active_action must be an ActiveAction, got {type(action).__name__}: {action!r:.200}")
    if action.name != POSITION_ACTION or action.plan_status != "running":
        return PrimitiveGoal()
    if not states.valid:
        return PrimitiveGoal(step=action.step, action=action.term, reason=f"perception: {states.reason}")
    if action.hypothesis is None:
        return PrimitiveGoal(step=action.step, action=action.term, reason="the action carries no tool_pose hypothesis")
    pose = abstract_layer().once("solver:position_goal", check_task(task), action.hypothesis,
                                 world_term(states, gripper), action.term, Var("Pose"))["Pose"]
    if pose.name == "no_pose":
        why = pose.args[0]
        dropped = tuple(literal_of(v) for v in why.args[0]) if isinstance(why, Term) else ()
        return PrimitiveGoal(step=action.step, action=action.term, dropped=dropped, reason=str(why))
    x, y, dropped = pose.args
    use = action.tool_use
    tool, place = states.by_id(use.tool), states.by_id(use.place)
    # The solver's pose is the held grasp's frame in the place's frame, aligned with it; the tool's frame T is that
    # frame in grasp 1 and half a turn from it in grasp 2: X_WT = X_WPlace X_PlaceG X_GT.
    turn = math.pi if states.held_grasp == 2 else 0.0
    return PrimitiveGoal(step=action.step, action=action.term, solved=True,
                         tool_pose=place.pose.compose(Pose2(float(x), float(y), turn)), handle=tool.handle,
                         dropped=tuple(literal_of(v) for v in dropped), reason="")


class Translator(LeafSystem):
    """Input `primitive_states` (PrimitiveStates) and `active_action` (ActiveAction); outputs
    `abstract_state` (tuple of Term, see abstract_state_of) and `primitive_goal` (PrimitiveGoal), both of `task`.
    `gripper` is (max opening, fingertip overlap) in metres, which graspable/1 judges a handle's width by."""

    def __init__(self, task: str, gripper: tuple[float, float] = BAXTER_GRIPPER):
        super().__init__()
        abstract_layer()
        self._task = check_task(task)
        self._gripper = tuple(float(v) for v in gripper)
        self._states = self.DeclareAbstractInputPort("primitive_states", AbstractValue.Make(PrimitiveStates()))
        self._action = self.DeclareAbstractInputPort("active_action", AbstractValue.Make(ActiveAction()))
        self.DeclareAbstractOutputPort(
            "abstract_state", lambda: AbstractValue.Make(()), self._calc_abstract_state,
            prerequisites_of_calc={self.input_port_ticket(self._states.get_index())})
        self.DeclareAbstractOutputPort(
            "primitive_goal", lambda: AbstractValue.Make(PrimitiveGoal()), self._calc_primitive_goal,
            prerequisites_of_calc={self.input_port_ticket(self._states.get_index()),
                                   self.input_port_ticket(self._action.get_index())})

    def _calc_abstract_state(self, context, output) -> None:
        output.set_value(abstract_state_of(self._task, self._states.Eval(context), self._gripper))

    def _calc_primitive_goal(self, context, output) -> None:
        output.set_value(primitive_goal_of(self._task, self._states.Eval(context), self._action.Eval(context),
                                           self._gripper))
