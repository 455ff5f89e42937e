"""One episode of the whole tool-use diagram: build it once, look, choose the tool, run until the plan ends.

`EpisodeRun` builds the diagram (diagrams/tool_use.py) and simulates it. The first look of its own detector
shows which tools lie on the table; a `choose` function (the teacher pointing at a tool, the learner's tool
selection, a perception id given on the command line) turns that look into the `Choice` of tool the planner is
held to. Then the simulator's monitor watches the episode every CHECK_EVERY simulated seconds, records the
actions as they run and what the robot sees, and stops the simulation when the plan completes or fails, or the
time limit passes. The outcome is judged from the plant alone (diagrams/experiments/judge.py).
"""

import dataclasses as dc
import json
import time
from collections.abc import Callable

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, EventStatus

from diagrams.experiments.judge import Judge
from diagrams.experiments.overlay import rgb_of
from diagrams.scenario import Scenario
from diagrams.tool_use import MakeToolUseDiagram
from systems.baxter_names import BAXTER_JOINTS
from systems.messages import ActiveAction, PrimitiveStates, Term, ToolUse

CHECK_EVERY = 0.05  # simulated seconds between two looks of the monitor (the planner's period)
SETTLE_TIME = 0.5  # simulated after the plan ends, so the cube is at rest when it is judged
AT_REST_SPEED = 0.02  # rad/s (m/s for the fingers): the arm is at rest below this joint speed
FINAL_STATUSES = ("complete", "failed", "no_plan")


@dc.dataclass(frozen=True)
class Choice:
    """The tool an episode uses: `tool` is a perception id; `hook`, when given, the one of its hooks the planner is
    held to, and `handle` its handle object of the grasp it is held to (world.pl's <tool>_grasp_<k>);
    `hypothesis`, when given, the tool_pose clause the planner uses in this episode ([Head | Body] Terms with
    Vars)."""

    tool: str
    hook: str | None = None
    hypothesis: list | None = None
    handle: str | None = None


class NoChoice(Exception):
    """What the first look showed leaves no tool to choose; the message says why. The episode ends before it
    starts."""


# A choice from the first look: the detector's record and the abstract state the translator made of it.
Chooser = Callable[[PrimitiveStates, tuple[Term, ...]], Choice]


@dc.dataclass
class ActionRecord:
    name: str
    args: list[str]
    start: float
    end: float | None = None
    step: int = 0


@dc.dataclass
class Outcome:
    """One episode. `result` is success or failure (physics, by the task: did the cube leave the tube, is it within
    reach?) or error (the episode could not be carried out: IK failure, dropped tool, lost detection, no plan, no
    tool to choose).
    `pose` is the constraint solver's goal for position_tool (None if it never ran): its plan step, whether it
    was solved, `tool_pose` (X_WT as x, y, yaw), `tool_pose_in_tube` (the solver's own x, y of T in the tube's
    frame, T aligned with it), the literals dropped to solve it and why it was not. `fixture_moved` is how far
    the task's fixture (the tube, or the wall) moved in the table plane."""

    result: str
    reason: str
    tool: str | None
    plan_status: str
    plan_reason: str
    actions: list[ActionRecord]
    abstract_state_before_pull: list[str]
    pose: dict | None
    cube_start: list[float]
    cube_end: list[float]
    fixture_moved: float
    simulated_s: float
    wall_s: float

    @property
    def placed_hook(self) -> str | None:
        """The hook the tool was placed with: position_tool's, as it ran (None if it never ran). The outcome is
        this hook's, whatever hook was asked for."""
        return next((ToolUse(*a.args).hook for a in self.actions if a.name == "position_tool"), None)

    @property
    def gripped_handle(self) -> str | None:
        """The handle object of the grasp the tool was last taken in: grip_tool's, as it ran (None if it never
        ran)."""
        return next((a.args[1] for a in reversed(self.actions) if a.name == "grip_tool"), None)

    def to_json(self) -> dict:
        return dc.asdict(self)

    def write(self, path) -> None:
        with open(path, "w") as f:
            json.dump(self.to_json(), f, indent=2)
            f.write("\n")


class EpisodeRun:
    """One episode: the diagram, its simulator and what happened. `choose` picks the tool from the episode's
    first look (None: the planner may use any tool); `hypothesis` is the tool_pose clause of the action models
    (None: the paper's default). `run` simulates until the plan ends or the time limit passes, then judges."""

    def __init__(self, scenario: Scenario, choose: Chooser | None = None, hypothesis=None,
                 meshcat: Meshcat | None = None, live: bool = False):
        self.diagram = MakeToolUseDiagram(scenario, None, hypothesis, meshcat)
        self.judge = Judge(scenario)
        self.choose = choose
        self.choice: Choice | None = None
        self.meshcat = meshcat
        self.simulator = Simulator(self.diagram)
        if live:
            self.simulator.set_target_realtime_rate(1.0)
        self.context = self.simulator.get_mutable_context()
        self._station = self.diagram.GetSubsystemByName("station")
        self._plant = self._station.GetSubsystemByName("plant")
        self._detector = self.diagram.GetSubsystemByName("object_detector")
        self._planner = self.diagram.GetSubsystemByName("planner")
        self._translator = self.diagram.GetSubsystemByName("translator")
        # What a learner watching the episode sees: (time, abstract state, whether the world was at rest: the arm
        # still, and looked at by the global camera since it stopped) at every check.
        self.trace: list[tuple[float, tuple, bool]] = []
        self.before_pull: tuple = ()  # the abstract state when the pull began
        self.first_look: tuple[PrimitiveStates, tuple] | None = None  # the record and abstract state chosen from
        self.first_image: np.ndarray | None = None  # the global camera's pixels that the first look saw

    def _pose(self, name: str) -> RigidTransform:
        context = self._plant.GetMyContextFromRoot(self.context)
        return RigidTransform(self._plant.GetBodyByName(name).EvalPoseInWorld(context))

    def _output(self, system, port: str, context=None):
        return system.GetOutputPort(port).Eval(system.GetMyContextFromRoot(context or self.context))

    def run(self, time_limit: float = 90.0) -> Outcome:
        wall = time.perf_counter()
        cube_start, fixture_start = self._pose("cube").translation(), self._pose(self.judge.fixture)
        self._actions: list[ActionRecord] = []
        self._pose_goal = None
        self._active = ActiveAction()
        self._next_check = CHECK_EVERY
        self._still_since = None  # since when the arm has been at rest
        if self.meshcat is not None:
            self.meshcat.StartRecording()
        # The detector looks at t = 0 and the planner plans from that look at its first update after it. At
        # t = 0 the camera's image is the one that look sees.
        if self.context.get_time() == 0.0:
            self.first_image = rgb_of(self._output(self._station, "global_camera.rgb_image"))
        self.simulator.AdvanceTo(min(CHECK_EVERY, time_limit))
        self._check(self.context)
        try:
            self._choose()
        except NoChoice as no_choice:
            return self._finish(cube_start, fixture_start, wall, error=str(no_choice))
        try:
            if self._active.plan_status not in FINAL_STATUSES:
                self._watch(time_limit)
            if self._actions and self._actions[-1].end is None:
                self._actions[-1].end = self.context.get_time()
            self.simulator.AdvanceTo(self.context.get_time() + SETTLE_TIME)
        except RuntimeError as failed:  # the physics diverged (SceneGraph refuses a non-finite pose): no outcome
            first_line = str(failed).splitlines()[0] if str(failed) else type(failed).__name__
            return self._finish(cube_start, fixture_start, wall, error=f"the simulation failed at "
                                f"{self.context.get_time():.2f} s: {first_line}")
        return self._finish(cube_start, fixture_start, wall, time_limit=time_limit)

    def _watch(self, time_limit: float) -> None:
        """Simulates to the time limit, or until the monitor ends the episode; a monitor already set on the
        simulator (a bench's recorder) goes on seeing every step."""
        other = self.simulator.get_monitor()

        def monitor(context) -> EventStatus:
            status = self._check(context)
            if other is not None and status.severity() != EventStatus.Severity.kReachedTermination:
                return other(context) or status
            return status

        self.simulator.set_monitor(monitor)
        self.simulator.AdvanceTo(time_limit)
        if other is None:
            self.simulator.clear_monitor()
        else:
            self.simulator.set_monitor(other)

    def close(self) -> None:
        """Frees the diagram and its simulator; what the episode recorded (its choice, first look, trace, state
        before the pull) stays."""
        release_python_systems(self.diagram)
        self.diagram = self.simulator = self.context = None
        self._station = self._plant = self._detector = self._planner = self._translator = None

    def _choose(self) -> None:
        states = self._output(self._detector, "primitive_states")
        abstract = self._output(self._translator, "abstract_state")
        self.first_look = (states, abstract)
        if self.choose is None:
            return
        self.choice = self.choose(states, abstract)
        self._planner.set_choice(self._planner.GetMyMutableContextFromRoot(self.context), self.choice.tool,
                                 self.choice.hook, self.choice.hypothesis, self.choice.handle)

    def _check(self, context) -> EventStatus:
        """The monitor: every CHECK_EVERY seconds, what the robot sees and which action runs; the simulation
        ends when the plan does."""
        now = context.get_time()
        if now < self._next_check - 1e-9:
            return EventStatus.DidNothing()
        self._next_check += CHECK_EVERY
        observed = self._output(self._translator, "abstract_state", context)
        speed = float(np.max(np.abs(self._output(self._station, "baxter.state", context)[len(BAXTER_JOINTS):])))
        if speed >= AT_REST_SPEED:
            self._still_since = None
        elif self._still_since is None:
            self._still_since = now
        settled = self._still_since is not None and self._looked_since(self._still_since, context)
        self.trace.append((now, observed, settled))
        active = self._active = self._output(self._planner, "active_action", context)
        actions = self._actions
        if active.plan_status == "running" and (not actions or actions[-1].step != active.step):
            if actions:
                actions[-1].end = now
            actions.append(ActionRecord(active.name, list(active.args), now, step=active.step))
            if active.name == "pull_cube":
                self.before_pull = observed
        if active.name == "position_tool" and (self._pose_goal is None or self._pose_goal["step"] != active.step):
            goal = self._output(self._translator, "primitive_goal", context)
            if goal.step == active.step:
                target = goal.tool_pose
                self._pose_goal = {"step": goal.step, "solved": goal.solved,
                                   "tool_pose": None if target is None else [target.x, target.y, target.yaw],
                                   "dropped": [str(t) for t in goal.dropped], "reason": goal.reason}
                if target is not None:  # the solver's own (x, y): the held tool's frame in its scene object's, aligned
                    scene_object = self._output(self._detector, "primitive_states", context).by_id(active.args[3])
                    X_UT = scene_object.pose.inverse().compose(target)
                    self._pose_goal["tool_pose_in_tube"] = [X_UT.x, X_UT.y]
        if active.plan_status in FINAL_STATUSES:
            return EventStatus.ReachedTermination(self._planner, f"the plan ended: {active.plan_status}")
        return EventStatus.Succeeded()

    def _looked_since(self, t: float, context) -> bool:
        """Whether the global camera has looked at the world since time t (it shows the cube where it is then)."""
        looks = self._detector.looks(self._detector.GetMyContextFromRoot(context)).global_camera
        return bool(looks) and looks[-1] >= t - 1e-9

    def _finish(self, cube_start, fixture_start, wall: float, time_limit: float | None = None,
                error: str | None = None) -> Outcome:
        if self.meshcat is not None:
            self.meshcat.StopRecording()
            self.meshcat.PublishRecording()
        active = self._active
        cube_end = self._pose("cube").translation()
        verdict = self.judge(cube_end, fixture_start, self._pose(self.judge.fixture))
        if error is not None:
            result, reason = "error", error
        elif verdict.success:
            result, reason = "success", verdict.reason
        elif active.plan_status in ("failed", "no_plan"):
            result, reason = "error", active.reason
        elif active.plan_status == "complete":
            result, reason = "failure", verdict.reason
        else:
            result, reason = "error", f"time limit of {time_limit:g} s reached during {active.name or 'planning'}"
        tool = self.choice.tool if self.choice is not None else None
        return Outcome(result, reason, tool, active.plan_status, active.reason, self._actions,
                       [str(t) for t in self.before_pull], self._pose_goal,
                       cube_start.tolist(), cube_end.tolist(), verdict.moved, self.context.get_time(),
                       time.perf_counter() - wall)


def release_python_systems(diagram: Diagram) -> None:
    """Lets a diagram that is done with be freed. pydrake 1.51 (Python 3.11) never collects a Diagram that holds
    systems written in Python: the reference cycles between them, the diagram and its builder pass through
    attributes its garbage collector does not see, so every episode's diagram, with its plants, scene graphs and
    renderer, would stay in memory for good (40 to 100 MB each). Emptying the Python systems' attributes breaks
    those cycles; the diagram must not be used afterwards."""
    systems = [diagram]
    while systems:
        system = systems.pop()
        if isinstance(system, Diagram):
            systems.extend(system.GetSystems())
        elif not type(system).__module__.startswith("pydrake."):
            system.__dict__.clear()


def look(scenario: Scenario) -> PrimitiveStates:
    """What the robot sees of the scenario before anything moves: its detector's first record."""
    def just_look(states, abstract) -> Choice:
        raise NoChoice("only looking")

    run = EpisodeRun(scenario, choose=just_look)
    run.run()
    run.close()
    return run.first_look[0]
