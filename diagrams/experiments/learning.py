"""Relational tool-use learning by trial and error: Algorithm 2 of the paper, each trial a full episode.

The teacher demonstrates first (the scenario's teacher_tool, with the teacher's own tool pose, in the grasp that
pose asks for): the robot records the abstract states, segments the trace by the actions it knows, and the
preconditions of the part no known action explains become the initial h_s (segmentation.py); G starts as the one
clause `true`. Then, trial after trial: generate the experiment (configurations.py: the cube where the last
success left it, or moved after a success), select the tool, the grasp to take it in and the hook (all of G, most
of h_s; or a test of the version space), let the constraint solver select the pose from h_s's spatial literals,
execute the episode, label it from physics, and generalise h_s (LGG) or specialise G (negative-based reduction)
(prolog/version_space.pl). An execution error (IK failure, dropped tool, lost detection) is no example: the trial
is repeated, at most twice; a use of a tool that cannot be carried out in a configuration, even so, or that the
solver finds no pose for, is not tried there again. Learning stops when the version space has converged on every
candidate at hand (or on all but those that could not be carried out: converged except for them, which counts as
not converged), when no tool is left to try, or after N trials.

Everything a run learns is in DIR/result.json, rewritten atomically after each trial: a run interrupted and
started again with the same DIR replays the recorded examples into the version space and goes on after the
last finished trial. Beside it, each attempt (attempt_name) leaves NAME_selection.png, the global camera's
image of the first look that the tool was chosen from, marked with what perception reported (the paper's
Fig. 4), and with --record NAME.html, its Meshcat replay.
"""

import dataclasses as dc
import json
from collections.abc import Callable
from pathlib import Path

from diagrams.experiments.configurations import (
    Place,
    configurations,
    imagined_record,
    learning_layout,
    next_configuration,
)
from diagrams.experiments.episode import Choice, EpisodeRun, NoChoice, look
from diagrams.experiments.learning_result import (
    RESULT_VERSION,
    Convergence,
    Demonstration,
    Execution,
    LearningResult,
    Selection,
    Trial,
    same_run,
)
from diagrams.experiments.overlay import write_global_overlay
from diagrams.experiments.randomize import with_cube
from diagrams.experiments.results import file_digest, write_atomically
from diagrams.experiments.segmentation import (
    demonstration_example,
    example_of,
    hook_that_pulled,
    tool_action_preconditions,
)
from diagrams.experiments.teacher import tool_chooser
from diagrams.experiments.version_space import LearningError, Option, Use, VersionSpace, candidates
from diagrams.scenario import Scenario
from systems.messages import PrimitiveStates, Term
from systems.translator import abstract_state_of

NO_POSE_IN_HAND = "preconditions_false"  # prolog/solver.pl: the state does not show the action's preconditions
DEMONSTRATION = "trial_00_demonstration"  # the demonstration's files in DIR (see attempt_name)


def attempt_name(trial: int, repeat: int = 0) -> str:
    """The name of an attempt's files in DIR: trial_NN, and trial_NN_repeat_R for the R-th repeat of trial NN
    after an execution error."""
    return f"trial_{trial:02d}" + (f"_repeat_{repeat}" if repeat else "")


@dc.dataclass(frozen=True)
class LearningSettings:
    consecutive_successes: int = 3  # K
    max_trials: int = 20  # N
    max_repeats: int = 2  # repeats of a trial that ended in an execution error
    episode_time_limit: float = 60.0


def without_candidates(options: list[Option], failed: list[tuple[Place, Use]]) -> list[Option]:
    """The options less the candidates of experiments that could not be carried out in their configuration."""
    kept = []
    for option in options:
        gone = {use for place, use in failed if place.term() == option.config}
        kept.append(Option(option.config, tuple(c for c in option.candidates if c.use not in gone)))
    return kept


def use_text(use: Use | None) -> str:
    """tool_3 (grasp 2), or - without a use."""
    return f"{use.tool} (grasp {use.grasp})" if use else "-"


def progress_line(trial: Trial) -> str:
    cube, bounds = trial.cube, trial.bounds
    g = f" of {len(bounds.g)}" if len(bounds.g) > 1 else ""
    return (f"trial {trial.trial:2d}: tool {use_text(trial.use):<17} cube {cube.side:<5} {cube.depth:.3f} m  "
            f"{trial.outcome:<7} |h_s| {bounds.hs_size:2d}  |h_g| {bounds.hg_size:2d}{g}  "
            f"({trial.label}; {trial.reason})")


def files_left(folder: Path) -> list[str]:
    """The files of a learning folder with no result.json that forbid starting there: all but the selection image a
    demonstration that failed leaves (the next start writes it again)."""
    return [p.name for p in folder.iterdir() if p.name != f"{DEMONSTRATION}_selection.png"] if folder.is_dir() else []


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

    def _load_previous(self) -> LearningResult | None:
        if not self.result_path.exists():
            leftovers = files_left(self.out)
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
        return LearningResult.from_json(previous)

    def _save(self, result: LearningResult) -> None:
        write_atomically(self.result_path, json.dumps(result.to_json(), indent=1, sort_keys=True) + "\n")

    # -- one episode --------------------------------------------------------------------------------------

    def _episode(self, scenario: Scenario, choose, name: str):
        meshcat = None
        if self.record:
            from pydrake.geometry import Meshcat, MeshcatParams
            meshcat = Meshcat(MeshcatParams(host="localhost"))
        run = EpisodeRun(scenario, choose=choose, meshcat=meshcat)
        outcome = run.run(time_limit=self.settings.episode_time_limit)
        if run.first_image is not None and run.first_look is not None:
            choice = run.choice or Choice("")
            write_global_overlay(self.out / f"{name}_selection.png", run.first_image, run.first_look[0].objects,
                                 scenario, choice.tool or None, choice.hook, choice.handle)
        if meshcat is not None and run.choice is not None:
            (self.out / f"{name}.html").write_text(meshcat.StaticHtml())
        run.close()
        return run, outcome

    # -- Algorithm 2 --------------------------------------------------------------------------------------

    def run(self) -> LearningResult:
        self.out.mkdir(parents=True, exist_ok=True)
        result = self._load_previous()
        if result is None:
            result = LearningResult(self.identity, self._demonstrate())
            self._save(result)
        else:
            self.progress(f"resuming after trial {len(result.trials)} from {self.result_path}")
        space = VersionSpace.from_demonstration(result.demonstration.example)
        for trial in result.trials:
            if trial.example is not None:
                space = space.updated(trial.label, trial.example)
        while not self._finished(result):
            options = self._options(result)
            failed = result.experiments_labelled(("none",))
            if space.converged(options) or space.converged(without_candidates(options, failed)):
                # Converged except for what could not be carried out, when h_s and G agree only on the rest.
                left_out = () if space.converged(options) else tuple(
                    f"{use_text(use)} with {use.hook}, cube {place.side} {place.depth:.3f} m" for place, use in failed)
                result.converged = Convergence(tuple(space.untested(options)), left_out)
                break
            trial, space = self._trial(result, space, options)
            result.trials.append(trial)
            self._save(result)  # before anything else, so that an interruption loses no finished trial
            self.progress(progress_line(trial))
        self._save(result)
        comment = (f"The tool_pose hypothesis learned by tooluse learn (Wicaksono & Sammut, Algorithm 2) from "
                   f"{self.identity['scenario']}, seed {self.seed}.")
        space.write_file(self.out / "hypothesis.pl", comment)
        from diagrams.experiments.plots import plot_learning_curve
        plot_learning_curve(result.to_json(), self.out / "learning_curve.png")
        return result

    def _demonstrate(self) -> Demonstration:
        scenario = self.layout
        run, outcome = self._episode(scenario, tool_chooser(scenario, None), DEMONSTRATION)
        tool = run.choice.tool
        self._look = run.first_look[0]
        if outcome.result != "success":
            raise LearningError(f"the teacher's demonstration with {scenario.teacher_tool} did not succeed: "
                                f"{outcome.result} ({outcome.reason})")
        new_action, use, example = demonstration_example(scenario.task, run.trace, tool)
        bounds = VersionSpace.from_demonstration(example).bounds()
        self.progress(f"demonstration: tool {scenario.teacher_tool} ({use_text(use)}), cube {scenario.cube.side} "
                      f"{scenario.cube.depth:.3f} m: {outcome.result}; |h_s| {bounds.hs_size}, "
                      f"|h_g| {bounds.hg_size}")
        return Demonstration(use, Place(scenario.cube.side, scenario.cube.depth), outcome.result,
                             outcome.simulated_s, new_action.texts(), example, bounds)

    def _finished(self, result: LearningResult) -> bool:
        return result.converged is not None or bool(result.stopped) or result.trial_count >= self.settings.max_trials

    def _current(self, result: LearningResult) -> Place:
        """The cube's place for the next trial: where the last trial had it, moved on after a success (the
        demonstration is one)."""
        last = result.last
        return next_configuration(self.scenario.task, self.seed, last.cube) if last.outcome == "success" else last.cube

    def _options(self, result: LearningResult) -> list[Option]:
        """An option for every place the cube can be put, the current one first: the candidates of the abstract
        state the robot expects there, from its last look at the scene with the cube put in that place (a fresh
        look when there is none, as after a resume)."""
        current = self._current(result)
        if self._look is None:
            self._look = look(with_cube(self.layout, *current))
        task = self.scenario.task
        return [Option(place.term(), candidates(task, abstract_state_of(task, imagined_record(task, self._look,
                                                                                              place))))
                for place in configurations(task, self.seed, current)]

    def _trial(self, result: LearningResult, space: VersionSpace, options: list[Option]):
        index = 1 + result.trial_count
        # A tool that failed in a configuration, or could not be carried out there even when repeated, is not
        # tried there again.
        tried = [(place.term(), use) for place, use in result.experiments_labelled(("negative", "none"))]
        repeats = result.trailing_repeats()
        experiment = space.choose_experiment(options, tried, result.longest_run(),
                                             self.settings.consecutive_successes)
        if experiment is None:
            result.stopped = "no tool is left to try, in this configuration or as a test in another"
            return Trial(index, self._current(result), "none", "error", result.stopped, space.bounds()), space
        place, use = Place.of_term(experiment.config), experiment.use
        selection = Selection(use, experiment.score, experiment.how, experiment.tested)

        def choose(states, abstract) -> Choice:
            """The experiment's tool, grasp and hook, as the trial's own first look shows them."""
            if not states.valid:
                raise NoChoice(f"perception: {states.reason}")
            if not {Term("hook", (use.tool, use.hook)), Term("handle", (use.tool, use.handle))} <= set(abstract):
                raise NoChoice(f"perception does not see {use.tool} with its hook {use.hook}")
            return Choice(use.tool, use.hook, space.experiment_hypothesis(experiment.example), use.handle)

        run, outcome = self._episode(with_cube(self.layout, *place), choose, attempt_name(index, repeats))
        if run.first_look is not None:
            self._look = run.first_look[0]
        if run.choice is None:
            return Trial(index, place, "none", "error", outcome.reason, space.bounds(), selection), space
        # The example is the grasp's and the hook's that the tool was taken and placed with (the planner is held to
        # the chosen ones).
        used = Use(use.tool, outcome.gripped_handle or use.handle, outcome.placed_hook or use.hook)
        reason, pulled = outcome.reason, None
        if outcome.result == "success":
            # A positive example is about the hook that took the cube out: one seen against the cube's back before
            # the pull. With none seen there (the placement pushed the cube off the planned hook, and the pull
            # caught it somehow), the state before the pull does not say how the tool did it: no example.
            pre = tool_action_preconditions(self.scenario.task, run.trace) or run.before_pull
            pulled = hook_that_pulled(pre, used.tool, used.hook)
            if pulled is not None:
                used = dc.replace(used, hook=pulled)
            else:
                reason = f"{reason}, but no hook of {used.tool} was seen against the cube's back before the pull"
        execution = Execution(used, outcome.pose, tuple(a.name for a in outcome.actions), tuple(outcome.cube_end),
                              outcome.simulated_s)
        # Algorithm 2 ends learning when the solver finds no pose (line 8); here the solver runs once the tool is
        # in hand, so no pose is this experiment's end, not learning's: the tool is not tried again in this
        # configuration. A pose whose preconditions the held tool no longer shows (it was lost from view) is an
        # execution error, repeated as any other.
        no_pose = (outcome.pose is not None and not outcome.pose["solved"]
                   and outcome.pose["reason"] != NO_POSE_IN_HAND)
        if pulled is not None:
            example, label = example_of(self.scenario.task, pre, used), "positive"
        elif outcome.result == "success":
            example, label = None, "none"
        elif outcome.result == "failure":
            example, label = example_of(self.scenario.task, run.before_pull or run.first_look[1], used), "negative"
        else:
            example, label = None, ("repeat" if repeats < self.settings.max_repeats and not no_pose else "none")
        if example is not None:
            space = space.updated(label, example)
        return Trial(index, place, label, outcome.result, reason, space.bounds(), selection, execution,
                     example), space
