"""Relational tool-use learning by trial and error: Algorithm 2 of the paper, each trial a full episode.

The teacher demonstrates first (the scenario's teacher_tool, with the teacher's own tool pose): the robot
records the abstract states, segments the trace by the actions it knows, and the preconditions of the part no
known action explains become the initial h_s (prolog/learner.pl); h_g starts as `true`. Then, trial after
trial: generate the experiment (the cube where the last success left it, or moved after a success), select
the tool (all of h_g, most of h_s), let the constraint solver select the pose from h_s's spatial literals,
execute the episode, label it from physics, and generalise h_s (LGG) or specialise h_g (negative-based
reduction) (prolog/ilp.pl). An execution error (IK failure, dropped tool, lost detection) is no example: the
trial is repeated, at most twice; a tool that cannot be used in a configuration, even so, or that the solver finds
no pose for, is not tried there again. Learning stops when the version space has converged, when no tool is left
to try, or after N trials.

Everything a run learns is in DIR/result.json, rewritten atomically after each trial: a run interrupted and
started again with the same DIR replays the recorded examples into the version space and goes on after the
last finished trial. Beside it, each attempt (attempt_name) leaves NAME_selection.png, the global camera's
image of the first look that the tool was chosen from, marked with what perception reported (the paper's
Fig. 4), and with --record NAME.html, its Meshcat replay.
"""

import dataclasses as dc
import itertools
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from diagrams.experiments.episode import Choice, EpisodeRun, NoChoice, look
from diagrams.experiments.overlay import write_global_overlay
from diagrams.experiments.randomize import with_cube, workable_scenario
from diagrams.experiments.results import file_digest, from_json, to_json, write_atomically
from diagrams.experiments.teacher import tool_chooser
from diagrams.scenario import Scenario, ScenarioError
from systems.messages import SIDES, TASK_GOAL, Pose2, PrimitiveStates, Term
from systems.prolog_engine import PrologError, Var
from systems.translator import abstract_layer, abstract_state_of

# Where the experimenter can put the cube (metres from the mouth to its front face): a shallow place and a deep
# one (its centre in the tube's back half), each drawn from the seed within these ranges, against either wall.
CONFIGURATION_DEPTHS = {"shallow": (0.04, 0.09), "deep": (0.11, 0.125)}
RESULT_VERSION = 2
NO_POSE_IN_HAND = "preconditions_false"  # prolog/solver.pl: the state does not show the action's preconditions
DEMONSTRATION = "trial_00_demonstration"  # the demonstration's files in DIR (see attempt_name)
TEACHER_YAW_DEG = 80.0  # the teacher's tool lies at most this far from W's x in a seed's layout (learning_layout)


def attempt_name(trial: int, repeat: int = 0) -> str:
    """The name of an attempt's files in DIR: trial_NN, and trial_NN_repeat_R for the R-th repeat of trial NN
    after an execution error."""
    return f"trial_{trial:02d}" + (f"_repeat_{repeat}" if repeat else "")


class LearningError(ScenarioError):
    """A learning run that cannot start or go on; the message says why."""


@dc.dataclass(frozen=True)
class LearningSettings:
    consecutive_successes: int = 3  # K
    max_trials: int = 20  # N
    max_repeats: int = 2  # repeats of a trial that ended in an execution error
    episode_time_limit: float = 60.0


def prolog():
    engine = abstract_layer()
    for name in ("ilp", "learner"):
        engine.load_project_file(name)
    return engine


def hypothesis_text(clause) -> str:
    return prolog().once("learner:hypothesis_text", clause, Var("Text"))["Text"].strip()


def body_size(clause) -> int:
    return len(clause.args[1])


@dc.dataclass
class VersionSpace:
    """The Prolog term version_space(Hs, Hg, Positives, Negatives); h_g shares h_s's variables, so the
    term is always passed whole."""

    term: Term

    @classmethod
    def from_demonstration(cls, example) -> "VersionSpace":
        return cls(prolog().once("ilp:init_version_space", example, Var("VS"))["VS"])

    @classmethod
    def from_file(cls, path: Path) -> "VersionSpace":
        """The version space of a hypothesis.pl that `tooluse learn` wrote; a file Prolog cannot read is a
        LearningError naming the file, the line and the column."""
        try:
            return cls(prolog().once("learner:read_hypothesis_file", str(path), Var("VS"))["VS"])
        except PrologError as error:
            if error.term == Term("error", (Term("existence_error", ("learned_hypothesis", str(path))),
                                            error.term.args[1])):
                raise LearningError(f"--hypothesis: {str(path)!r} holds no learned/2 fact: it is not a hypothesis "
                                    f"file written by tooluse learn") from None
            raise LearningError(f"--hypothesis: {error.message}") from None

    def updated(self, label: str, example) -> "VersionSpace":
        result = prolog().once("ilp:update_version_space", self.term, label, example, Var("VS"))
        if result is None:
            raise LearningError(f"the ILP core could not take a {label} example")
        return VersionSpace(result["VS"])

    @property
    def hs(self):
        return self.term.args[0]

    def hg_clause(self):
        return prolog().once("ilp:hg_clause", self.hs, self.term.args[1], Var("C"))["C"]

    def experiment_hypothesis(self, how: str = "exploit") -> list:
        return prolog().once("learner:experiment_hypothesis", self.term, how, Var("H"))["H"]

    def choose_experiment(self, options: list, tried: list, successes: int, k: int):
        """learner:choose_experiment/6: experiment(Config, Tool, Hook, Example, Score, How, Tested), or None."""
        result = prolog().once("learner:choose_experiment", self.term, options, tried, successes, k, Var("E"))
        return None if result is None else result["E"]

    def converged(self, options: list) -> list[dict] | None:
        """When h_s and h_g agree on every candidate of the options, the conditions of h_s that learning never
        tested, each with the reason it could not be tested; None while the version space can still shrink."""
        result = prolog().once("learner:converged", self.term, options, Var("U"))
        if result is None:
            return None
        return [{"literal": u.args[0], "reason": u.args[1]} for u in result["U"]]

    def select_tool(self, state, tried: list[tuple[str, str]]):
        candidates = prolog().once("learner:candidates", list(state), Var("Cs"))["Cs"]
        pairs = [Term("-", (tool, hook)) for tool, hook in tried]
        result = prolog().once("learner:select_tool", self.term, candidates, pairs, Var("Choice"))
        return None if result is None else result["Choice"]

    def summary(self) -> dict:
        hg = self.hg_clause()
        return {"hs": hypothesis_text(self.hs), "hg": hypothesis_text(hg), "hs_size": body_size(self.hs),
                "hg_size": body_size(hg)}


def settled_states(trace) -> list[list]:
    """The states of a trace seen while the arm was at rest, as a robot watching a demonstration sees the
    world between actions. While the arm moves, perception's cube (2 Hz) lags the tool that pushes it (10 Hz),
    and the literals between the two flicker."""
    kept = []
    for _, state, at_rest in trace:
        if at_rest and (not kept or kept[-1] != list(state)):
            kept.append(list(state))
    return kept


def tool_action_model(trace):
    """The new action of a trace: action(tool_action, Pre, Add, Delete) for the change that took the cube out
    of the tube and no known action explains, in the settled states of the trace; None when the robot never
    saw the cube come out."""
    found = prolog().once("learner:tool_action_model", settled_states(trace), TASK_GOAL, Var("Action"))
    return None if found is None else found["Action"]


def tool_action_preconditions(trace):
    """The literals true before the tool action (see tool_action_model), or None."""
    action = tool_action_model(trace)
    return None if action is None else action.args[1]


def demonstration_example(trace, tool: str):
    """The new action model the demonstration shows, and the first positive example: its preconditions about
    the tool's handle and hook, the cube and the tube."""
    action = tool_action_model(trace)
    if action is None:
        raise LearningError("the demonstration never took the cube out of the tube as the robot saw it, so "
                            "there is no tool action to learn from")
    before = action.args[1]
    hooks = [lit.args[1] for lit in before if isinstance(lit, Term) and lit.name == "hook" and lit.args[0] == tool]
    # The hook that did the work is the one the tool pose placed against the cube.
    touching = [h for h in hooks if Term("touching", (h, "cube", "back")) in before] or hooks
    if not touching:
        raise LearningError(f"the demonstration's tool {tool} has no hook")
    model = {"pre": [str(t) for t in before], "add": [str(t) for t in action.args[2]],
             "delete": [str(t) for t in action.args[3]]}
    return model, example_of(before, tool, touching[0])


def example_of(state, tool: str, hook: str):
    result = prolog().once("learner:example", list(state), tool, hook, Var("E"), Var("Found"))
    if result["Found"] != "true":
        raise LearningError(f"no example for tool {tool} with hook {hook}: the cube is not in a tube")
    return result["E"]


def configuration_depths(seed: int) -> dict[str, float]:
    """The seed's shallow and deep places for the cube (see CONFIGURATION_DEPTHS)."""
    rng = np.random.default_rng([seed, 1])
    return {name: round(float(rng.uniform(*bounds)), 3) for name, bounds in CONFIGURATION_DEPTHS.items()}


def learning_layout(scenario: Scenario, seed: int) -> Scenario:
    """The world a seed learns in: seed 0 is the scenario as written (the paper's experiment); any other seed
    draws the whole layout, turned (the tube's, the tools' places and yaws, and so perception's ids and order), one
    the right arm can work in with the cube at every place of the seed's configurations, with the cube at the
    seed's shallow place. The teacher sets up its own demonstration: the cube against the wall its tool's hook is
    on (the seed's draw when its tool has hooks on both sides), its tool lying within TEACHER_YAW_DEG of W's x, so
    that the hook's side and end are the shape's own in the tool's frame (whose back end is the end away from the
    robot; turned further, the hook would be at the front, on the other side, and the teacher's pose, the paper's,
    would have no hook to place)."""
    if seed == 0:
        return scenario
    teacher = scenario.teacher_tool
    sides = {hook.side for hook in scenario.shapes[teacher].hooks} if teacher else set()
    shallow = configuration_depths(seed)["shallow"]

    def teacher_square(layout: Scenario) -> bool:
        return not teacher or abs(next(t for t in layout.tools if t.name == teacher).yaw_deg) < TEACHER_YAW_DEG

    def demonstration_side(layout: Scenario) -> str:
        return next(iter(sides)) if len(sides) == 1 and sides <= set(SIDES) else layout.cube.side

    layout = workable_scenario(scenario, seed, accept=teacher_square,
                               cubes=lambda layout: configurations(seed, (demonstration_side(layout), shallow)))
    return with_cube(layout, demonstration_side(layout), shallow)


def next_configuration(seed: int, side: str, depth: float) -> tuple[str, float]:
    """Where the experimenter puts the cube after a success at (side, depth), as Algorithm 2's generate_experiment:
    against the other wall, at the seed's deep place if it was shallow and its shallow place if it was deep."""
    depths = configuration_depths(seed)
    deep = depth >= CONFIGURATION_DEPTHS["deep"][0]
    return {"left": "right", "right": "left"}[side], depths["shallow" if deep else "deep"]


def configurations(seed: int, current: tuple[str, float]) -> list[tuple[str, float]]:
    """The cube's places the experimenter can set up, the current one first: against either wall, at the seed's
    shallow and deep places."""
    depths = configuration_depths(seed).values()
    return [current] + [(side, depth) for side in SIDES for depth in depths if (side, depth) != current]


def imagined_record(record: PrimitiveStates, side: str, depth: float) -> PrimitiveStates:
    """What the robot expects to see with the cube put against the `side` wall, `depth` behind the mouth: the
    record with its cube moved there, in the tube as perception measured it."""
    tube, cube = record.by_id("tube"), record.by_id("cube")
    size = cube.extent.width_x
    free = tube.free_space
    y = free.y_max - size / 2 if side == "left" else free.y_min + size / 2
    x, y = tube.pose.apply((depth + size / 2, y))
    moved = dc.replace(cube, pose=Pose2(float(x), float(y), tube.pose.yaw))
    return dc.replace(record, objects=tuple(moved if o.id == "cube" else o for o in record.objects))


def configuration_term(side: str, depth: float) -> Term:
    return Term("config", (side, depth))


def experiments_labelled(trials: list[dict], labels: tuple[str, ...]) -> list[tuple[str, float, str, str]]:
    """(side, depth, tool, hook) of each trial with a tool and one of these labels ("none": it could not be
    carried out, even when repeated)."""
    return [(t["cube"]["side"], t["cube"]["depth"], t["tool"], t["hook"]) for t in trials
            if t["label"] in labels and t["tool"]]


def without_candidates(options: list[Term], failed: list[tuple[str, float, str, str]]) -> list[Term]:
    """The options less the candidates of experiments that could not be carried out in their configuration: what
    the robot cannot do tells nothing of where h_s and h_g disagree, so convergence does not wait for it."""
    kept = []
    for option in options:
        config, candidates = option.args
        gone = {(tool, hook) for side, depth, tool, hook in failed if configuration_term(side, depth) == config}
        kept.append(Term("-", (config, [c for c in candidates if tuple(c.args[0].args) not in gone])))
    return kept


def trailing_repeats(trials: list[dict]) -> int:
    """How often the trial under way has already been repeated: the repeats at the end of the record (a repeat
    keeps the configuration, so they are all of this trial)."""
    return len(list(itertools.takewhile(lambda t: t["label"] == "repeat", reversed(trials))))


def same_run(a: dict, b: dict) -> bool:
    """The same scenario (by content, wherever the file is), seed, settings and result format."""
    keys = ("scenario_sha256", "seed", "settings", "version")
    return all(a.get(k) == b.get(k) for k in keys)


def progress_line(trial: dict) -> str:
    tool = trial["tool"] or "-"
    cube = trial["cube"]
    return (f"trial {trial['trial']:2d}: tool {tool:<7} cube {cube['side']:<5} {cube['depth']:.3f} m  "
            f"{trial['outcome']:<7} |h_s| {trial['hs_size']:2d}  |h_g| {trial['hg_size']:2d}  "
            f"({trial['label']}; {trial['reason']})")


class LearningRun:
    def __init__(self, scenario: Scenario, scenario_path: Path, seed: int, out_dir: Path,
                 settings: LearningSettings = LearningSettings(), record: bool = False,
                 progress: Callable[[str], None] = print):
        self.scenario, self.seed, self.out, self.settings = scenario, seed, Path(out_dir), settings
        self.layout = learning_layout(scenario, seed)
        self.record, self.progress = record, progress
        self._look: PrimitiveStates | None = None  # the last first look: the scene in the current configuration
        # The scenario by its file's name and content, never its path: result.json is the same wherever it runs.
        self.identity = {"scenario": Path(scenario_path).name, "scenario_sha256": file_digest(Path(scenario_path)),
                         "seed": seed, "settings": dc.asdict(settings), "version": RESULT_VERSION}
        self.result_path = self.out / "result.json"

    # -- the result file --------------------------------------------------------------------------------

    def _load_previous(self) -> dict | None:
        if not self.result_path.exists():
            # A demonstration that failed leaves its selection image, which the next start writes again.
            leftovers = [p.name for p in self.out.iterdir()
                         if p.name != f"{DEMONSTRATION}_selection.png"] if self.out.is_dir() else []
            if leftovers:
                raise LearningError(f"--out {str(self.out)!r} holds files but no result.json ({leftovers[:5]}); "
                                    f"give an empty or new folder")
            return None
        try:
            previous = json.loads(self.result_path.read_text())
        except json.JSONDecodeError as error:
            raise LearningError(f"{self.result_path} is not a learning result ({error})") from None
        if not same_run(previous.get("identity", {}), self.identity):
            theirs = previous.get("identity", {})
            raise LearningError(f"--out {str(self.out)!r} holds another run's results (scenario "
                                f"{theirs.get('scenario')!r}, seed {theirs.get('seed')!r}); use another folder")
        return previous

    def _save(self, result: dict) -> None:
        write_atomically(self.result_path, json.dumps(result, indent=1, sort_keys=True) + "\n")

    # -- one episode --------------------------------------------------------------------------------------

    def _episode(self, scenario: Scenario, choose, name: str):
        meshcat = None
        if self.record:
            from pydrake.geometry import Meshcat, MeshcatParams
            meshcat = Meshcat(MeshcatParams(host="localhost"))
        run = EpisodeRun(scenario, choose=choose, meshcat=meshcat)
        outcome = run.run(time_limit=self.settings.episode_time_limit)
        if run.first_image is not None and run.first_look is not None:
            tool, hook = (run.choice.tool, run.choice.hook) if run.choice is not None else (None, None)
            write_global_overlay(self.out / f"{name}_selection.png", run.first_image, run.first_look[0].objects,
                                 scenario, tool, hook)
        if meshcat is not None and run.choice is not None:
            (self.out / f"{name}.html").write_text(meshcat.StaticHtml())
        run.close()
        return run, outcome

    # -- Algorithm 2 --------------------------------------------------------------------------------------

    def run(self) -> dict:
        self.out.mkdir(parents=True, exist_ok=True)
        result = self._load_previous()
        if result is None:
            result = {"identity": self.identity, "demonstration": self._demonstrate(), "trials": []}
            self._save(result)
        else:
            self.progress(f"resuming after trial {len(result['trials'])} from {self.result_path}")
        space = VersionSpace.from_demonstration(from_json(result["demonstration"]["example"]))
        for trial in result["trials"]:
            if trial["label"] in ("positive", "negative"):
                space = space.updated(trial["label"], from_json(trial["example"]))
        while not self._finished(result):
            options = self._options(result)
            failed = experiments_labelled(result["trials"], ("none",))
            untested = space.converged(without_candidates(options, failed))
            if untested is not None:
                result["converged"] = {"untested": untested,
                                       "not_carried_out": [f"{tool} with {hook}, cube {side} {depth:.3f} m"
                                                           for side, depth, tool, hook in failed]}
                break
            trial, space = self._trial(result, space, options)
            result["trials"].append(trial)
            result["summary"] = self._summary(result)
            self._save(result)  # before anything else, so that an interruption loses no finished trial
            self.progress(progress_line(trial))
        result["summary"] = self._summary(result)
        self._save(result)
        comment = (f"The tool_pose hypothesis learned by tooluse learn (Wicaksono & Sammut, Algorithm 2) from "
                   f"{self.identity['scenario']}, seed {self.seed}.")
        prolog().once("learner:write_hypothesis_file", str(self.out / "hypothesis.pl"), space.term, comment)
        from diagrams.experiments.plots import plot_learning_curve
        plot_learning_curve(result, self.out / "learning_curve.png")
        return result

    def _demonstrate(self) -> dict:
        scenario = self.layout
        run, outcome = self._episode(scenario, tool_chooser(scenario, None), DEMONSTRATION)
        tool = run.choice.tool
        self._look = run.first_look[0]
        if outcome.result != "success":
            raise LearningError(f"the teacher's demonstration with {scenario.teacher_tool} did not succeed: "
                                f"{outcome.result} ({outcome.reason})")
        new_action, example = demonstration_example(run.trace, tool)
        space = VersionSpace.from_demonstration(example)
        summary = space.summary()
        self.progress(f"demonstration: tool {scenario.teacher_tool} ({tool}), cube {scenario.cube.side} "
                      f"{scenario.cube.depth:.3f} m: {outcome.result}; |h_s| {summary['hs_size']}, "
                      f"|h_g| {summary['hg_size']}")
        return {"tool": tool, "cube": {"side": scenario.cube.side, "depth": scenario.cube.depth},
                "outcome": outcome.result, "simulated_s": outcome.simulated_s, "new_action": new_action,
                "example": to_json(example),
                **summary}

    def _finished(self, result: dict) -> bool:
        trials = [t for t in result["trials"] if t["label"] != "repeat"]
        return bool(result.get("converged") or result.get("stopped")) or len(trials) >= self.settings.max_trials

    @staticmethod
    def _longest_run(result: dict) -> int:
        """The longest run of consecutive successes among the trials' examples."""
        longest = run = 0
        for trial in (t for t in result["trials"] if t["label"] in ("positive", "negative")):
            run = run + 1 if trial["label"] == "positive" else 0
            longest = max(longest, run)
        return longest

    def _current(self, result: dict) -> tuple[str, float]:
        """The cube's place for the next trial: where the last trial had it, moved on after a success (the
        demonstration is one)."""
        last = result["trials"][-1] if result["trials"] else result["demonstration"]
        side, depth = last["cube"]["side"], last["cube"]["depth"]
        if last["outcome"] == "success":
            return next_configuration(self.seed, side, depth)
        return side, depth

    def _options(self, result: dict) -> list[Term]:
        """Config-Candidates for every place the cube can be put, the current one first: the abstract state the
        robot expects there, from its last look at the scene with the cube put in that place (a fresh look when
        there is none, as after a resume)."""
        current = self._current(result)
        if self._look is None:
            self._look = look(with_cube(self.layout, *current))
        options = []
        for side, depth in configurations(self.seed, current):
            record = imagined_record(self._look, side, depth)
            candidates = prolog().once("learner:candidates", list(abstract_state_of(record)), Var("Cs"))["Cs"]
            options.append(Term("-", (configuration_term(side, depth), candidates)))
        return options

    def _trial(self, result: dict, space: VersionSpace, options: list[Term]):
        index = 1 + sum(t["label"] != "repeat" for t in result["trials"])
        # A tool that failed in a configuration, or could not be carried out there even when repeated, is not
        # tried there again.
        tried = [Term("-", (Term("-", (configuration_term(side, depth), tool)), hook))
                 for side, depth, tool, hook in experiments_labelled(result["trials"], ("negative", "none"))]
        repeats = trailing_repeats(result["trials"])
        experiment = space.choose_experiment(options, tried, self._longest_run(result),
                                             self.settings.consecutive_successes)
        side, depth = self._current(result)
        record = {"trial": index, "cube": {"side": side, "depth": depth}, "tool": None, "hook": None}
        if experiment is None:
            result["stopped"] = "no tool is left to try in this configuration"
            return {**record, "label": "none", "outcome": "error", "reason": result["stopped"],
                    **space.summary()}, space
        config, tool, hook, _, score, how, tested = experiment.args
        side, depth = config.args
        record.update(cube={"side": side, "depth": depth}, tool=tool, hook=hook, score=score, selection=how,
                      tested=list(tested))

        def choose(states, abstract) -> Choice:
            """The experiment's tool and hook, as the trial's own first look shows them."""
            if not states.valid:
                raise NoChoice(f"perception: {states.reason}")
            if Term("hook", (tool, hook)) not in abstract:
                raise NoChoice(f"perception does not see {tool} with its hook {hook}")
            return Choice(tool, hook, space.experiment_hypothesis(how))

        run, outcome = self._episode(with_cube(self.layout, side, depth), choose, attempt_name(index, repeats))
        if run.first_look is not None:
            self._look = run.first_look[0]
        if run.choice is None:
            return {**record, "label": "none", "outcome": "error", "reason": outcome.reason,
                    **space.summary()}, space
        # The example is the hook's that the tool was placed with (the planner is held to the chosen one).
        used = outcome.placed_hook or hook
        record.update(hook_used=used, pose=outcome.pose, outcome=outcome.result, reason=outcome.reason,
                      plan=[a.name for a in outcome.actions], cube_end=outcome.cube_end,
                      simulated_s=outcome.simulated_s)
        # Algorithm 2 ends learning when the solver finds no pose (line 8); here the solver runs once the tool is
        # in hand, so no pose is this experiment's end, not learning's: the tool is not tried again in this
        # configuration. A pose whose preconditions the held tool no longer shows (it was lost from view) is an
        # execution error, repeated as any other.
        no_pose = (outcome.pose is not None and not outcome.pose["solved"]
                   and outcome.pose["reason"] != NO_POSE_IN_HAND)
        if outcome.result == "success":
            example = example_of(tool_action_preconditions(run.trace) or run.before_pull, tool, used)
            label = "positive"
        elif outcome.result == "failure":
            example, label = example_of(run.before_pull or run.first_look[1], tool, used), "negative"
        else:
            example, label = None, ("repeat" if repeats < self.settings.max_repeats and not no_pose else "none")
        if example is not None:
            space = space.updated(label, example)
            record["example"] = to_json(example)
        record["label"] = label
        record.update(space.summary())
        return record, space

    def _summary(self, result: dict) -> dict:
        trials = [t for t in result["trials"] if t["label"] != "repeat"]
        converged = "converged" in result
        last = result["trials"][-1] if result["trials"] else result["demonstration"]
        return {"converged": converged, "untested": result["converged"]["untested"] if converged else None,
                "trials": len(trials),
                "trials_to_convergence": len(trials) if converged else None,
                "examples": 1 + sum(t["label"] in ("positive", "negative") for t in result["trials"]),
                "initial_hs_size": result["demonstration"]["hs_size"], "final_hs_size": last["hs_size"],
                "final_hg_size": last["hg_size"], "final_hs": last["hs"], "final_hg": last["hg"],
                "stopped": result.get("stopped", "")}
