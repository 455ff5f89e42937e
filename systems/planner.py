"""The planner system: plans over the abstract state with prolog/planner.pl and publishes the active
action (the paper's /abs_action topic).

The plan and the index of the active action are the system's abstract state, updated periodically:
- `waiting`: no plan yet; the first abstract state with an object in it (a cube, tube or tool) is
  planned from.
- `running`: the active action is plan[index]. It is done when its add effects (as the planner expects
  them, instantiated at planning time) all hold in the observed abstract state while its controller is not
  still running it, or when the controller reports `done` for it; then the next action becomes active.
  When the controller reports `failed`, the planner replans from the observed state, at most
  `max_replans` times, and then reports `failed`.
- `complete`, `failed`, `no_plan`: final; `reason` says why for the last two.
Every activation of an action gets a new `step` number; a controller report counts only for the step
it names, so a stale report about an earlier activation is ignored.

`next_progress` is the whole update as a plain function, so it can be tested without a simulator.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cache

from pydrake.common.value import AbstractValue, Value
from pydrake.systems.framework import LeafSystem

from systems.messages import OBJECT_KINDS, ActiveAction, ControllerStatus, Immutable, Term
from systems.prolog_engine import Var, engine
from systems.tasks import check_task, task_goal


@dataclass(frozen=True)
class PlanProgress(Immutable):
    """The planner's abstract state: the plan, each action's expected add effects, the active index, and the
    hypothesis the plan was made with."""

    plan: tuple[Term, ...] = ()
    effects: tuple[tuple[Term, ...], ...] = ()
    index: int = 0
    step: int = 0
    status: str = "waiting"
    reason: str = ""
    replans: int = 0
    hypothesis: object = None


@dataclass(frozen=True)
class PlanResult:
    """A plan with each action's expected add effects, or no plan and the reason; `hypothesis` is the tool_pose
    clause it was made with."""

    found: bool
    plan: tuple[Term, ...] = ()
    effects: tuple[tuple[Term, ...], ...] = ()
    reason: str = ""
    hypothesis: object = None


@dataclass(frozen=True)
class PlannerChoice(Immutable):
    """What a planner plans with: `tool`, `hook` and `handle` (perception's ids and world.pl's part names; None:
    any; the handle is the tool's grasp) and the tool_pose `hypothesis` (a clause or [Head | Body] list of Terms
    and Vars)."""

    tool: str | None = None
    hook: str | None = None
    hypothesis: object = None
    handle: str | None = None


@cache
def default_hypothesis(task: str) -> Term:
    """The paper's tool_pose clause for `task` (actions:default_tool_pose_hypothesis/2), as a Term with Vars (read
    once)."""
    prolog = engine()
    prolog.load_project_file("actions")
    return prolog.once("actions:default_tool_pose_hypothesis", check_task(task), Var("Clause"))["Clause"]


def make_plan(task: str, abstract_state: tuple[Term, ...], goal: Term, hypothesis: object) -> PlanResult:
    """Plans from `abstract_state` to `goal` with prolog/planner.pl, the action models of `task` and the tool_pose
    `hypothesis` (raises PrologError if the goal names an object the state does not have, or the hypothesis is
    malformed)."""
    prolog = engine()
    prolog.load_project_file("planner")
    state = list(abstract_state)
    result = prolog.once("planner:plan", check_task(task), hypothesis, state, goal, Var("Result"))["Result"]
    if result.name == "no_plan":
        return PlanResult(found=False, reason=str(result.args[0]), hypothesis=hypothesis)
    actions = result.args[0]
    effects = prolog.once("planner:planned_effects", task, hypothesis, state, actions, Var("Effects"))["Effects"]
    return PlanResult(found=True, plan=tuple(_action_term(a) for a in actions),
                      effects=tuple(tuple(_action_term(e) for e in added) for added in effects), hypothesis=hypothesis)


def restricted_to_choice(abstract_state: tuple[Term, ...], tool: str, hook: str | None = None,
                         handle: str | None = None) -> tuple[Term, ...]:
    """The abstract state with every other tool, and each literal about it or its parts, left out, and, when
    `hook` (`handle`) is given, each literal about the tool's other hooks (its other grasp's handle): what the
    robot attends to once a tool (and the hook to use it by, and the grasp to take it in) has been chosen for it,
    by the teacher or by the learner. A handle the hand already holds the tool by stays."""
    others = {t.args[0] for t in abstract_state if t.name == "tool" and t.args[0] != tool}
    others |= {t.args[0] for t in abstract_state if t.name == "part_of" and t.args[1] in others}
    if hook is not None:
        others |= {t.args[1] for t in abstract_state if t.name == "hook" and t.args[0] == tool and t.args[1] != hook}
    if handle is not None:
        held = {t.args[1] for t in abstract_state if t.name == "gripping"}
        others |= {t.args[1] for t in abstract_state
                   if t.name == "handle" and t.args[0] == tool and t.args[1] != handle and t.args[1] not in held}
    return tuple(t for t in abstract_state if not others.intersection(a for a in t.args if isinstance(a, str)))


def _action_term(value: object) -> Term:
    return value if isinstance(value, Term) else Term(value)


def _planned(progress: PlanProgress, result: PlanResult, replans: int, why: str = "") -> PlanProgress:
    if not result.found:
        reason = f"{why}; replanning: {result.reason}" if why else result.reason
        return replace(progress, status="no_plan", reason=reason, replans=replans)
    status = "running" if result.plan else "complete"
    return PlanProgress(plan=result.plan, effects=result.effects, index=0, step=progress.step + 1,
                        status=status, reason=why, replans=replans, hypothesis=result.hypothesis)


def _sees_objects(observed: tuple[Term, ...]) -> bool:
    return any(t.name in OBJECT_KINDS for t in observed)


def next_progress(progress: PlanProgress, observed: tuple[Term, ...], controller: ControllerStatus,
                  plan: Callable[[tuple[Term, ...]], PlanResult], max_replans: int) -> PlanProgress:
    """One update of the planner: `observed` is the abstract state, `plan` plans from a state."""
    if progress.status == "waiting":
        return _planned(progress, plan(observed), replans=0) if _sees_objects(observed) else progress
    if progress.status != "running":
        return progress
    active = progress.plan[progress.index]
    about_active = controller.step == progress.step and controller.action == active.name
    if about_active and controller.state == "failed":
        why = f"{active} failed" + (f": {controller.message}" if controller.message else "")
        if progress.replans >= max_replans:
            return replace(progress, status="failed", reason=f"{why}; gave up after {progress.replans} replans")
        return _planned(progress, plan(observed), replans=progress.replans + 1, why=why)
    # The observed effects end an action only while its controller is not still carrying it out: a held
    # tool passes over its target (in the table plane) before it is lowered there.
    effects_hold = set(progress.effects[progress.index]) <= set(observed)
    still_running = about_active and controller.state == "running"
    if (effects_hold and not still_running) or (about_active and controller.state == "done"):
        index = progress.index + 1
        status = "running" if index < len(progress.plan) else "complete"
        return replace(progress, index=index, step=progress.step + 1, status=status)
    return progress


def active_action_of(progress: PlanProgress) -> ActiveAction:
    """What the planner publishes for its state."""
    if progress.status != "running":
        return ActiveAction(index=progress.index, step=progress.step, plan_status=progress.status,
                            reason=progress.reason, plan=progress.plan, hypothesis=progress.hypothesis)
    action = progress.plan[progress.index]
    return ActiveAction(name=action.name, args=tuple(action.args), index=progress.index, step=progress.step,
                        plan_status="running", reason=progress.reason, plan=progress.plan,
                        hypothesis=progress.hypothesis)


class PrologPlanner(LeafSystem):
    """Inputs `abstract_state` (tuple of Term, from the Translator) and `controller_status`
    (ControllerStatus); output `active_action` (ActiveAction, which carries the hypothesis its plan was made
    with), computed from the abstract state only (no direct feedthrough). Updates every `period` seconds.

    It plans for `task` (systems/tasks.py), to `goal` (None: the task's). What it plans with is a parameter of the
    context, a PlannerChoice: the tool and the hook it is held to (None: any) and the tool_pose hypothesis. `tool`,
    `hook` and `hypothesis` (None: the paper's default) are its default; `set_choice` sets it in a context, e.g.
    once the first look has shown which tools there are."""

    def __init__(self, task: str, goal: Term | None = None, period: float = 0.05, max_replans: int = 3,
                 tool: str | None = None, hook: str | None = None, hypothesis: object = None):
        super().__init__()
        if goal is not None and not isinstance(goal, Term):
            raise TypeError(f"goal must be a Term, got {goal!r}")
        if period <= 0 or max_replans < 0:
            raise ValueError(f"need period > 0 and max_replans >= 0, got {period}, {max_replans}")
        engine().load_project_file("planner")
        self._task = check_task(task)
        self._goal = task_goal(task) if goal is None else goal
        self._max_replans = max_replans
        self._hypothesis = default_hypothesis(task) if hypothesis is None else hypothesis
        self._choice = self.DeclareAbstractParameter(Value[object](self._chosen(tool, hook, hypothesis, None)))
        self._observed = self.DeclareAbstractInputPort("abstract_state", AbstractValue.Make(()))
        self._controller = self.DeclareAbstractInputPort("controller_status",
                                                         AbstractValue.Make(ControllerStatus()))
        self._progress = self.DeclareAbstractState(AbstractValue.Make(PlanProgress()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, self._update)
        self.DeclareAbstractOutputPort(
            "active_action", lambda: AbstractValue.Make(ActiveAction()), self._calc_active_action,
            prerequisites_of_calc={self.abstract_state_ticket(self._progress)})

    def _update(self, context, state) -> None:
        observed = self._observed.Eval(context)
        controller = self._controller.Eval(context)
        if not isinstance(observed, tuple) or not all(isinstance(t, Term) for t in observed):
            raise TypeError(f"abstract_state must be a tuple of Term, got {observed!r:.200}")
        if not isinstance(controller, ControllerStatus):
            raise TypeError(f"controller_status must be a ControllerStatus, got {controller!r:.200}")
        progress = context.get_abstract_state(self._progress).get_value()
        choice = context.get_abstract_parameter(self._choice).get_value()
        if choice.tool is not None:
            observed = restricted_to_choice(observed, choice.tool, choice.hook, choice.handle)
        updated = next_progress(progress, observed, controller,
                                lambda s: make_plan(self._task, s, self._goal, choice.hypothesis), self._max_replans)
        state.get_mutable_abstract_state(self._progress).set_value(updated)

    def set_choice(self, context, tool: str | None, hook: str | None = None, hypothesis: object = None,
                   handle: str | None = None) -> None:
        """Plans, in `context` (this system's), only with `tool` and, if given, its `hook` and its `handle` (the
        grasp to take it in) (perception's ids, world.pl's part names; None: with any), by the tool_pose
        `hypothesis` (None: this planner's own)."""
        context.get_mutable_abstract_parameter(self._choice).set_value(self._chosen(tool, hook, hypothesis, handle))

    def _chosen(self, tool: str | None, hook: str | None, hypothesis: object, handle: str | None) -> PlannerChoice:
        if (hook is not None or handle is not None) and tool is None:
            raise ValueError(f"a hook or a handle ({hook!r}, {handle!r}) is chosen with its tool, got tool None")
        return PlannerChoice(tool, hook, self._hypothesis if hypothesis is None else hypothesis, handle)

    def _calc_active_action(self, context, output) -> None:
        output.set_value(active_action_of(context.get_abstract_state(self._progress).get_value()))
