"""Relational tool-use learning by trial and error: Algorithm 2 of the paper, each trial a full episode.

The teacher demonstrates first (the scenario's teacher_tool, with the teacher's own tool pose): the robot
records the abstract states, segments the trace by the actions it knows, and the preconditions of the part no
known action explains become the initial h_s (prolog/learner.pl); h_g starts as `true`. Then, trial after
trial: generate the experiment (the cube where the last success left it, or moved after a success), select
the tool (all of h_g, most of h_s), let the constraint solver select the pose from h_s's spatial literals,
execute the episode, label it from physics, and generalise h_s (LGG) or specialise h_g (negative-based
reduction) (prolog/ilp.pl). An execution error (IK failure, dropped tool, lost detection) is no example: the
trial is repeated, at most twice. Learning stops after K consecutive successes or N trials.

Everything a run learns is in DIR/result.json, rewritten atomically after each trial: a run interrupted and
started again with the same DIR replays the recorded examples into the version space and goes on after the
last finished trial.
"""

import dataclasses as dc
import hashlib
import itertools
import json
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np

from diagrams.randomize import with_cube
from diagrams.scenario import Scenario, ScenarioError
from diagrams.tool_use import EpisodeRun, observe_scene, resolve_tool
from systems.prolog_engine import Term, Var
from systems.translator import abstract_layer

GOAL = Term("out_of_tube", ("cube", "tube"))
CUBE_DEPTHS = (0.04, 0.12)  # the range the cube is moved in after a success, metres from the mouth
RESULT_VERSION = 1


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


# Terms to and from JSON: atoms and numbers as themselves, compounds as {"f": name, "a": [args]}.

def to_json(value):
    if isinstance(value, Term):
        return {"f": value.name, "a": [to_json(a) for a in value.args]}
    if isinstance(value, list | tuple):
        return [to_json(v) for v in value]
    if isinstance(value, Var):
        raise LearningError(f"an example must be ground, found the variable {value.name}")
    return value


def from_json(value):
    if isinstance(value, dict):
        return Term(value["f"], tuple(from_json(a) for a in value["a"]))
    if isinstance(value, list):
        return [from_json(v) for v in value]
    return value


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

    def experiment_hypothesis(self, how: str = "version_space") -> list:
        return prolog().once("learner:experiment_hypothesis", self.term, how, Var("H"))["H"]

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
    found = prolog().once("learner:tool_action_model", settled_states(trace), GOAL, Var("Action"))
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


def cube_after(seed: int, successes: int, first_side: str) -> tuple[str, float]:
    """Where the cube is put after the `successes`-th success: against the other wall than before (the
    demonstration's cube is against `first_side`), at a seeded random depth."""
    other = {"left": "right", "right": "left"}[first_side]
    side = other if successes % 2 else first_side
    depth = round(float(np.random.default_rng([seed, successes]).uniform(*CUBE_DEPTHS)), 3)
    return side, depth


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


def file_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write_atomically(path: Path, text: str) -> None:
    temporary = path.with_name(path.name + ".partial")
    temporary.write_text(text)
    os.replace(temporary, path)


class LearningRun:
    def __init__(self, scenario: Scenario, scenario_path: Path, seed: int, out_dir: Path,
                 settings: LearningSettings = LearningSettings(), record: bool = False,
                 progress: Callable[[str], None] = print):
        self.scenario, self.seed, self.out, self.settings = scenario, seed, Path(out_dir), settings
        self.record, self.progress = record, progress
        self.identity = {"scenario": str(scenario_path), "scenario_sha256": file_digest(Path(scenario_path)),
                         "seed": seed, "settings": dc.asdict(settings), "version": RESULT_VERSION}
        self.result_path = self.out / "result.json"

    # -- the result file --------------------------------------------------------------------------------

    def _load_previous(self) -> dict | None:
        if not self.result_path.exists():
            leftovers = [p.name for p in self.out.iterdir()] if self.out.is_dir() else []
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

    def _episode(self, scenario: Scenario, tool: str, hypothesis, name: str):
        meshcat = None
        if self.record:
            from pydrake.geometry import Meshcat, MeshcatParams
            meshcat = Meshcat(MeshcatParams(host="localhost"))
        run = EpisodeRun(scenario, tool=tool, hypothesis=hypothesis, meshcat=meshcat)
        outcome = run.run(time_limit=self.settings.episode_time_limit)
        if meshcat is not None:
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
            trial, space = self._trial(result, space)
            result["trials"].append(trial)
            result["summary"] = self._summary(result)
            self._save(result)  # before anything else, so that an interruption loses no finished trial
            self.progress(progress_line(trial))
        result["summary"] = self._summary(result)
        self._save(result)
        comment = (f"The tool_pose hypothesis learned by tooluse learn (Wicaksono & Sammut, Algorithm 2) from "
                   f"{self.identity['scenario']}, seed {self.seed}.")
        prolog().once("learner:write_hypothesis_file", str(self.out / "hypothesis.pl"), space.term, comment)
        from diagrams.learning_curve import plot_learning_curve
        plot_learning_curve(result, self.out / "learning_curve.png")
        return result

    def _demonstrate(self) -> dict:
        scenario = self.scenario
        tool = resolve_tool(scenario, None)
        run, outcome = self._episode(scenario, tool, None, "trial_00_demonstration")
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
        return (self._consecutive(result) >= self.settings.consecutive_successes
                or len(trials) >= self.settings.max_trials or bool(result.get("stopped")))

    @staticmethod
    def _consecutive(result: dict) -> int:
        count = 0
        for trial in reversed([t for t in result["trials"] if t["label"] in ("positive", "negative")]):
            if trial["label"] != "positive":
                break
            count += 1
        return count

    def _configuration(self, result: dict) -> tuple[str, float]:
        successes = 1 + sum(t["label"] == "positive" for t in result["trials"])  # the demonstration was one
        return cube_after(self.seed, successes, self.scenario.cube.side)

    def _trial(self, result: dict, space: VersionSpace):
        index = 1 + sum(t["label"] != "repeat" for t in result["trials"])
        side, depth = self._configuration(result)
        scenario = with_cube(self.scenario, side, depth)
        here = [t for t in result["trials"] if t["cube"] == {"side": side, "depth": depth}]
        # A tool that failed here, or could not be carried out even when repeated, is not tried here again.
        tried = [(t["tool"], t["hook"]) for t in here if t["label"] in ("negative", "none") and t["tool"]]
        repeats = trailing_repeats(result["trials"])
        states, abstract = observe_scene(scenario)
        record = {"trial": index, "cube": {"side": side, "depth": depth}, "tool": None, "hook": None}
        if not states.valid:
            result["stopped"] = f"perception: {states.reason}"
            return {**record, "label": "none", "outcome": "error", "reason": result["stopped"],
                    **space.summary()}, space
        choice = space.select_tool(abstract, tried)
        if choice is None:
            result["stopped"] = "no tool is left to try in this configuration"
            return {**record, "label": "none", "outcome": "error", "reason": result["stopped"],
                    **space.summary()}, space
        tool, hook, _, score, how = choice.args
        run, outcome = self._episode(scenario, tool, space.experiment_hypothesis(how), f"trial_{index:02d}")
        record.update(tool=tool, hook=hook, score=score, selection=how, pose=outcome.pose,
                      outcome=outcome.result, reason=outcome.reason, plan=[a.name for a in outcome.actions],
                      cube_end=outcome.cube_end, simulated_s=outcome.simulated_s)
        if outcome.pose is not None and not outcome.pose["solved"]:
            result["stopped"] = f"no pose for the tool: {outcome.pose['reason']}"  # Algorithm 2, line 8
        if outcome.result == "success":
            example, label = example_of(tool_action_preconditions(run.trace) or run.before_pull, tool, hook), "positive"
        elif outcome.result == "failure":
            example, label = example_of(run.before_pull or abstract, tool, hook), "negative"
        else:
            example, label = None, ("repeat" if repeats < self.settings.max_repeats else "none")
        if example is not None:
            space = space.updated(label, example)
            record["example"] = to_json(example)
        record["label"] = label
        record.update(space.summary())
        return record, space

    def _summary(self, result: dict) -> dict:
        trials = [t for t in result["trials"] if t["label"] != "repeat"]
        converged = self._consecutive(result) >= self.settings.consecutive_successes
        last = result["trials"][-1] if result["trials"] else result["demonstration"]
        return {"converged": converged, "trials": len(trials),
                "trials_to_convergence": len(trials) if converged else None,
                "examples": 1 + sum(t["label"] in ("positive", "negative") for t in result["trials"]),
                "initial_hs_size": result["demonstration"]["hs_size"], "final_hs_size": last["hs_size"],
                "final_hg_size": last["hg_size"], "final_hs": last["hs"], "final_hg": last["hg"],
                "stopped": result.get("stopped", "")}


def evaluate(hypothesis_file: Path, scenario: Scenario, episodes: int, seed: int,
             progress: Callable[[str], None] = print, time_limit: float = 60.0) -> dict:
    """Runs the learned model on `episodes` fresh configurations (the cube, the tube and the tools placed at
    random, seeded): each selects its tool by the version space and its pose by the constraint solver."""
    from diagrams.randomize import randomized_scenario

    path = Path(hypothesis_file)
    if not path.is_file():
        raise LearningError(f"--hypothesis: {str(path)!r} does not exist")
    space = VersionSpace(prolog().once("learner:read_hypothesis_file", str(path), Var("VS"))["VS"])
    rows = []
    for k in range(episodes):
        configuration = randomized_scenario(scenario, seed * 1000 + k)
        states, abstract = observe_scene(configuration)
        choice = space.select_tool(abstract, []) if states.valid else None
        if choice is None:
            row = {"episode": k, "cube": configuration.cube.side, "tool": None, "outcome": "error",
                   "reason": states.reason or "no tool to select"}
        else:
            tool = choice.args[0]
            run = EpisodeRun(configuration, tool=tool, hypothesis=space.experiment_hypothesis())
            outcome = run.run(time_limit)
            run.close()
            row = {"episode": k, "cube": configuration.cube.side, "depth": configuration.cube.depth, "tool": tool,
                   "outcome": outcome.result, "reason": outcome.reason}
        rows.append(row)
        progress(f"episode {k + 1}/{episodes}: cube {row['cube']:<5} tool {row['tool']}  {row['outcome']} "
                 f"({row['reason']})")
    successes = sum(r["outcome"] == "success" for r in rows)
    return {"hypothesis": str(path), "episodes": rows, "successes": successes,
            "success_rate": successes / episodes if episodes else 0.0}
