"""The translator (the paper's /translator node, section 4.1): primitive states in, abstract state and
primitive goal out.

`abstract_state_of(states)` asserts perception's record in the Prolog world model (prolog/world.pl) and
returns the ground literals that hold, as a sorted tuple of `Term`s, e.g.
Term('attached_side', ('tool_1_handle', 'tool_1_hook_1', 'left')). `primitive_goal_of(states, action)`
runs the constraint solver (prolog/solver.pl) for the active position_tool action and returns where the
held tool must go. `Translator` is the Drake system around both; its outputs are computed in output
callbacks from its inputs, so it has direct feedthrough and the planner's discrete state breaks the
translator -> planner -> translator cycle.
"""

from __future__ import annotations

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from systems.messages import ActiveAction, Box2, DetectedObject, Pose2, PrimitiveGoal, PrimitiveStates, Term
from systems.prolog_engine import PrologEngine, Var, engine

ABSTRACT_LAYER_FILES = ("world", "actions", "solver")
POSITION_ACTION = "position_tool"


def abstract_layer() -> PrologEngine:
    """The process's Prolog engine with the world model, the action models and the solver loaded."""
    prolog = engine()
    for name in ABSTRACT_LAYER_FILES:
        prolog.load_project_file(name)
    return prolog


def use_tool_pose_hypothesis(hypothesis) -> None:
    """The action models use the tool_pose clause `hypothesis` ([Head | Body] Terms with Vars; None: the paper's
    default) from now on."""
    prolog = abstract_layer()
    if hypothesis is None:
        prolog.once("actions:reset_tool_pose_hypothesis")
    else:
        prolog.once("actions:set_tool_pose_hypothesis", list(hypothesis))


def _box_term(box: Box2) -> Term:
    return Term("box", box.corners())


def object_term(obj: DetectedObject) -> Term:
    """The world model's term for one detected object (see world:replace_objects/2). Hooks go as boxes:
    the world model derives their end and side from the geometry."""
    if obj.kind == "cube":
        return Term("cube", (obj.id, _box_term(obj.world_box())))
    if obj.kind == "tube":
        return Term("tube", (obj.id, _box_term(obj.world_box()), _box_term(obj.part_in_world(obj.free_space))))
    return Term("tool", (obj.id, _box_term(obj.world_box()), _box_term(obj.part_in_world(obj.handle)),
                         [_box_term(obj.part_in_world(hook.box)) for hook in obj.hooks]))


def _checked_record(states: object) -> PrimitiveStates:
    if not isinstance(states, PrimitiveStates):
        raise TypeError(f"primitive_states must be a PrimitiveStates record, got {type(states).__name__}: "
                        f"{states!r:.200}")
    return states


def load_world(prolog: PrologEngine, states: PrimitiveStates) -> None:
    """Replaces the world model's primitive facts by those of the record."""
    held = [states.held_tool] if states.held_tool is not None else []
    prolog.once("world:replace_objects", [object_term(o) for o in states.objects if o.kind != "unknown"], held)


def literal_of(value: object) -> Term:
    """A ground literal returned by Prolog (an atom or a compound of atoms) as a Term."""
    term = value if isinstance(value, Term) else Term(value) if isinstance(value, str) else None
    if term is None or not all(isinstance(arg, str) for arg in term.args):
        raise TypeError(f"not a ground literal of atoms: {value!r}")
    return term


def abstract_state_of(states: PrimitiveStates) -> tuple[Term, ...]:
    """Every ground literal that holds in the record, sorted by name then arguments. An invalid record
    (perception cannot be trusted) gives the empty state."""
    states = _checked_record(states)
    if not states.valid:
        return ()
    prolog = abstract_layer()
    load_world(prolog, states)
    literals = prolog.once("world:abstract_state", Var("Literals"))["Literals"]
    return tuple(sorted((literal_of(v) for v in literals), key=lambda t: (t.name, t.args)))


def primitive_goal_of(states: PrimitiveStates, action: ActiveAction) -> PrimitiveGoal:
    """The solver's pose for `action` when it is a running position_tool, else an unsolved goal."""
    states = _checked_record(states)
    if not isinstance(action, ActiveAction):
        raise TypeError(f"active_action must be an ActiveAction, got {type(action).__name__}: {action!r:.200}")
    if action.name != POSITION_ACTION or action.plan_status != "running":
        return PrimitiveGoal()
    if not states.valid:
        return PrimitiveGoal(step=action.step, action=action.term, reason=f"perception: {states.reason}")
    prolog = abstract_layer()
    load_world(prolog, states)
    pose = prolog.once("solver:position_goal", action.term, Var("Pose"))["Pose"]
    if pose.name == "no_pose":
        why = pose.args[0]
        dropped = tuple(literal_of(v) for v in why.args[0]) if isinstance(why, Term) else ()
        return PrimitiveGoal(step=action.step, action=action.term, dropped=dropped, reason=str(why))
    dx, dy, dropped = pose.args
    tool = states.by_id(action.args[0])
    target = Pose2(tool.pose.x + dx, tool.pose.y + dy, tool.pose.yaw)
    return PrimitiveGoal(step=action.step, action=action.term, solved=True, tool_pose=target, handle=tool.handle,
                         dropped=tuple(literal_of(v) for v in dropped), reason="")


class Translator(LeafSystem):
    """Input `primitive_states` (PrimitiveStates) and `active_action` (ActiveAction); outputs
    `abstract_state` (tuple of Term, see abstract_state_of) and `primitive_goal` (PrimitiveGoal)."""

    def __init__(self):
        super().__init__()
        abstract_layer()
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
        output.set_value(abstract_state_of(self._states.Eval(context)))

    def _calc_primitive_goal(self, context, output) -> None:
        output.set_value(primitive_goal_of(self._states.Eval(context), self._action.Eval(context)))
