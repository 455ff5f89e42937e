"""Evaluation of learned hypotheses on fresh random layouts: each episode selects its tool, grasp and hook by a
learned version space and its pose by the constraint solver, and physics judges it.

Episode k runs layout seed * 1000 + k (diagrams/experiments/randomize.py's workable_scenario: a layout the right arm
can work in, or whose cube it cannot take out with any tool at hand), whichever worker runs it and whenever, so the
report is the same for any number of workers (diagrams/experiments/parallel.py). Every model evaluated runs on the
same layouts.

Before anything runs, the experimenter's knowledge of the layout (diagrams/experiments/reach.py on the scenario's
true boxes; never shown to the robot) decides whether the cube can be taken out at all:
  no_tool       the geometry of the tools at hand allows no way: in no grasp is a hook on the cube's side that
                the constraint solver can put behind the cube between the walls and before the back wall;
  unreachable   the geometry allows some way, and the arm can carry out none (IK).
Only these leave the denominator of the second rate, each with its count and reason; nothing the robot does
afterwards moves an episode out of it, and the first rate is over all episodes.

Then each model runs. The robot chooses among the uses (tool, grasp, hook) its first look shows, those its own IK,
on what it perceived, can carry out with the model's pose: the version space's highest ranked that satisfies every
clause of G. When none does, the model refuses. A refusal or a failure is checked by physics: the other ways the
layout allows (never the model's own choice) are tried in turn, until one takes the cube out; then the refusal or
failure is the model's failure ("but ... takes the cube out"). A check that does not succeed, or errs, changes
nothing. Outcomes:
  success       the cube left the tube;
  failure       the plan ran and the cube stayed, or the model refused where another way takes the cube out;
  refused       the model refused, and no other way took the cube out when tried;
  error         the episode could not be carried out (no plan, IK, a lost or dropped tool, the time limit, ...);
  no_tool, unreachable  (above).
The report holds no path and no wall time, so the same hypotheses, scenario and seed give the same file, bit for
bit. Beside it, every episode that did not succeed leaves its first look (first_look_name): the global camera's
image the tool was chosen from, marked with what perception reported, the chosen tool, grasp and hook.
"""

import math
from collections.abc import Callable
from pathlib import Path
from statistics import NormalDist

from diagrams.experiments.episode import Choice, EpisodeRun, NoChoice
from diagrams.experiments.overlay import global_overlay, png_bytes
from diagrams.experiments.parallel import Workers, scenario_from_text, scenario_text
from diagrams.experiments.randomize import workable_scenario
from diagrams.experiments.reach import ArmReach, Reach, layout_record, placement_hypothesis
from diagrams.experiments.results import file_digest
from diagrams.experiments.teacher import scenario_tool_of, teacher_tool_id
from diagrams.experiments.version_space import LearningError, ToolChoice, Use, VersionSpace
from diagrams.scenario_loading import LoadScenario
from systems.messages import PrimitiveStates, grasp_of

Z_95 = NormalDist().inv_cdf(0.975)  # 1.95996...
OUTCOMES = ("success", "failure", "refused", "error", "no_tool", "unreachable")
# The categories proved before anything runs, which leave the second rate's denominator, and why.
EXCLUDED = {"no_tool": "the geometry of the tools at hand allows no way to take the cube out (proved from the "
                       "layout before anything ran)",
            "unreachable": "the geometry allows a way and the arm can carry out none (proved by IK on the layout "
                           "before anything ran)"}


def wilson_interval(successes: int, trials: int, z: float = Z_95) -> tuple[float, float]:
    """Wilson's score interval for a binomial proportion (Wilson 1927): unlike p +- z sqrt(p(1-p)/n) it stays in
    [0, 1] and is not empty at 0 or n successes. (0, 1) when there are no trials."""
    if trials == 0:
        return 0.0, 1.0
    p, n = successes / trials, trials
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def layout_seed(seed: int, episode: int) -> int:
    return seed * 1000 + episode


def first_look_name(episode: int, model: int | None = None) -> str:
    """The file of an episode's first look, marked, beside evaluation.json (with several models, model's)."""
    prefix = "" if model is None else f"model_{model:02d}_"
    return f"{prefix}episode_{episode:03d}_first_look.png"


def way_text(use: Use) -> str:
    return f"{use.tool} in grasp {use.grasp} with {use.hook}"


def feasible_choice(task: str, space: VersionSpace, states: PrimitiveStates, abstract,
                    reach: ArmReach) -> ToolChoice | None:
    """The version space's choice for `task` among the uses the first look shows that the robot's own solver and
    IK, on what it perceived, can carry out with the pose the choice would run with (every literal of the tool_pose
    hypothesis kept, and the arm's moves planned): the highest ranked that satisfies G, or when none is left, the
    choice beyond the version space (the model refuses it); None when no use is left at all."""
    tried: list[Use] = []
    while (choice := space.select_tool(task, abstract, tried)) is not None and choice.satisfies_hg:
        if reach.way(states, choice.use, space.experiment_hypothesis(choice.example)).possible:
            return choice
        tried.append(choice.use)
    return choice


def version_space_chooser(task: str, space: VersionSpace, reach: ArmReach, chosen: list):
    """The episode's choice by the version space (feasible_choice), with the conditions of G and h_s's placement as
    the tool_pose hypothesis; the choice, or None when no use satisfies G (the model refuses: the episode ends
    before it starts), is appended to `chosen`."""
    def choose(states, abstract) -> Choice:
        choice = feasible_choice(task, space, states, abstract, reach) if states.valid else None
        if choice is None:
            raise NoChoice(states.reason or "no tool the arm can use")
        if not choice.satisfies_hg:
            chosen.append(None)
            raise NoChoice("no tool at hand satisfies h_g")
        chosen.append(choice)
        use = choice.use
        return Choice(use.tool, use.hook, space.experiment_hypothesis(choice.example), use.handle)
    return choose


def configuration_of(scenario, seed: int, episode: int, reach: ArmReach | None = None):
    """Episode k's layout: one the right arm can work in, or whose cube it cannot take out with any tool at hand."""
    return workable_scenario(scenario, layout_seed(seed, episode), reach, out_of_reach=True)


def proof_of(reach: Reach) -> tuple[str, str] | None:
    """The category and reason of a layout proved impossible before anything runs (EXCLUDED), or None."""
    if reach.possible:
        return None
    if reach.geometry_allows:
        ways = "; ".join(f"{way_text(w.use)}: {w.arm}" for w in reach.geometry_allows)
        return "unreachable", f"{EXCLUDED['unreachable']}: {ways}"
    why = "; ".join(f"{way_text(w.use)}: {w.geometry}" for w in reach.ways) or "no tool at hand has a hook"
    return "no_tool", f"{EXCLUDED['no_tool']}: {why}"


class PhysicsChecks:
    """The layout's possible ways (by the scenario's names of the tools) tried by physics, each at most once for all
    the models of an episode: whether one takes the cube out where a model refused or failed."""

    def __init__(self, configuration, reach: Reach, time_limit: float):
        self._configuration, self._ways, self._time_limit = configuration, [w.use for w in reach.possible], time_limit
        self._outcomes: dict[Use, str] = {}

    def _outcome(self, use: Use) -> str:
        if use not in self._outcomes:
            def choose(states, abstract) -> Choice:
                """The way, its tool pointed at as the teacher points at a tool, named as perception names it."""
                tool = teacher_tool_id(self._configuration, use.tool, states)
                return Choice(tool, use.hook.replace(use.tool, tool, 1),
                              placement_hypothesis(self._configuration.task),
                              use.handle.replace(use.tool, tool, 1))
            run = EpisodeRun(self._configuration, choose=choose)
            self._outcomes[use] = run.run(self._time_limit).result
            run.close()
        return self._outcomes[use]

    def working_way(self, own: Use | None) -> tuple[Use | None, list[str]]:
        """The first way other than `own` (the model's) that takes the cube out, and the outcome of each tried
        before it."""
        tried = []
        for use in self._ways:
            if use == own:
                continue
            outcome = self._outcome(use)
            if outcome == "success":
                return use, tried
            tried.append(f"{way_text(use)}: {outcome}")
        return None, tried


def scenario_use(configuration, choice: ToolChoice | None, states: PrimitiveStates) -> Use | None:
    """The model's choice with its tool named as the scenario names it (the experimenter's record's names)."""
    if choice is None:
        return None
    placement = scenario_tool_of(configuration, choice.use.tool, states)
    if placement is None:
        return None
    tool, name = choice.use.tool, placement.name
    return Use(name, choice.use.handle.replace(tool, name, 1), choice.use.hook.replace(tool, name, 1))


def labelled(result: str, reason: str, refused: bool, proof: tuple[str, str] | None,
             working_way: Callable[[], tuple[Use | None, list[str]]]) -> tuple[str, str]:
    """An episode's outcome and reason (the module's doc) from the model's run (its result and reason, and whether it
    refused), the layout's proof (proof_of), and `working_way`, the physics checks of the other ways
    (PhysicsChecks.working_way for the model's own use), called only for a refusal or a failure."""
    if result == "success":  # physics decides; were the layout proved impossible, the proof was wrong
        return result, reason if proof is None else f"{reason}, though the layout was proved impossible: {proof[1]}"
    if proof is not None:
        return proof[0], f"{proof[1]} (the model: {result}, {reason})"
    if not (refused or result == "failure"):
        return result, reason
    works, tried = working_way()
    if works is not None:
        return "failure", f"{reason}; but {way_text(works)} takes the cube out"
    result = "refused" if refused else result
    return result, f"{reason}; no other way took the cube out when tried ({'; '.join(tried)})" if tried else reason


def model_episode(space: VersionSpace, configuration, reach: ArmReach, proof, checks: PhysicsChecks,
                  time_limit: float) -> tuple[dict, bytes | None]:
    """One model on the episode's layout: its row and, if it did not succeed, its first look marked (PNG)."""
    chosen: list = []
    run = EpisodeRun(configuration, choose=version_space_chooser(configuration.task, space, reach, chosen))
    outcome = run.run(time_limit)
    run.close()
    choice = chosen[0] if chosen else None
    own = scenario_use(configuration, choice, run.first_look[0])
    result, reason = labelled(outcome.result, outcome.reason, chosen == [None], proof,
                              lambda: checks.working_way(own))
    placement = scenario_tool_of(configuration, outcome.tool, run.first_look[0]) if outcome.tool else None
    hook = outcome.placed_hook or (choice.use.hook if choice else None)
    handle = outcome.gripped_handle or (choice.use.handle if choice else None)
    first_look = None
    if result != "success" and run.first_image is not None:
        first_look = png_bytes(global_overlay(run.first_image, run.first_look[0].objects, configuration,
                                              outcome.tool, hook, handle))
    return {"tool": outcome.tool, "grasp": grasp_of(handle)[1] if handle else None,
            "shape": placement.shape if placement else None, "hook": hook, "outcome": result,
            "reason": reason}, first_look


def evaluation_episode(space_terms: list, scenario_yaml: str, seed: int, episode: int,
                       time_limit: float) -> list[tuple[dict, bytes | None]]:
    """One episode of the evaluation for every model (version space terms) on the same layout: the report's row of
    each, and its first look marked if it did not succeed. A pure function of its arguments, so that it can run in
    any worker, and again if a worker dies."""
    scenario = scenario_from_text(scenario_yaml)
    reach = ArmReach(scenario)
    configuration = configuration_of(scenario, seed, episode, reach)
    layout = reach.reach(layout_record(configuration))
    proof = proof_of(layout)
    checks = PhysicsChecks(configuration, layout, time_limit)
    common = {"episode": episode, "layout_seed": layout_seed(seed, episode),
              "cube": {"side": configuration.cube.side, "depth": configuration.cube.depth},
              **place_yaw(configuration), "ways": len(layout.possible)}
    rows = []
    for term in space_terms:
        row, first_look = model_episode(VersionSpace(term), configuration, reach, proof, checks, time_limit)
        rows.append(({**common, **row}, first_look))
    return rows


def place_yaw(configuration) -> dict:
    """The yaw of the task's place in a layout, as a row names it: tube_yaw_deg (the tube's axis), or zone_yaw_deg
    (the reach task's zone's)."""
    if configuration.task == "reach":
        return {"zone_yaw_deg": configuration.zone.yaw_deg}
    return {"tube_yaw_deg": configuration.tube.yaw_deg}


def episode_line(row: dict, episodes: int, model: str = "") -> str:
    cube = row["cube"]
    grasp = f"grasp {row['grasp']}, " if row.get("grasp") else ""
    place, yaw = next((key.removesuffix("_yaw_deg"), row[key]) for key in ("tube_yaw_deg", "zone_yaw_deg")
                      if key in row)
    return (f"{model}episode {row['episode'] + 1:3d}/{episodes}: tool {row['tool'] or '-'} ({row['shape'] or '-'}, "
            f"{grasp}hook {row['hook'] or '-'})  cube {cube['side']:<5} {cube['depth']:.3f} m  {place} "
            f"{yaw:+4.0f} deg  {row['outcome']:<7} ({row['reason']})")


def summarize(rows: list[dict]) -> dict:
    """The totals of a model's episodes: a count per outcome; the success rate over all episodes with its Wilson
    95 % interval; each excluded category with its count and reason; the success rate over the episodes not
    proved impossible, with its interval."""
    counts = {outcome: sum(r["outcome"] == outcome for r in rows) for outcome in OUTCOMES}
    low, high = wilson_interval(counts["success"], len(rows))
    possible = len(rows) - sum(counts[category] for category in EXCLUDED)
    low_p, high_p = wilson_interval(counts["success"], possible)
    return {"counts": counts, "successes": counts["success"], "episodes_run": len(rows),
            "success_rate": counts["success"] / len(rows) if rows else 0.0, "success_rate_wilson95": [low, high],
            "excluded": [{"category": category, "count": counts[category], "reason": reason}
                         for category, reason in EXCLUDED.items()],
            "possible": possible, "success_rate_possible": counts["success"] / possible if possible else 0.0,
            "success_rate_possible_wilson95": [low_p, high_p]}


def hypothesis_files(path: Path) -> list[tuple[str, Path]]:
    """The hypotheses a --hypothesis names: a hypothesis.pl, or a multi-seed learning folder's (summary.json beside
    seed-NN/hypothesis.pl), each with its label (the file's name, or its seed's folder)."""
    path = Path(path)
    if path.is_file():
        return [(path.name, path)]
    if path.is_dir():
        found = sorted((p.parent.name, p) for p in path.glob("seed-*/hypothesis.pl"))
        if found:
            return found
        raise LearningError(f"--hypothesis: {str(path)!r} holds no seed-NN/hypothesis.pl: it is not a multi-seed "
                            f"learning folder written by tooluse learn --seeds")
    raise LearningError(f"--hypothesis: {str(path)!r} does not exist")


def evaluate(hypothesis: Path, scenario_file: Path, episodes: int, seed: int, workers: Workers | None = None,
             progress: Callable[[str], None] = print, time_limit: float = 60.0, looks: Path | None = None) -> dict:
    """Runs the learned model, or each of a multi-seed folder's, on `episodes` fresh layouts of the scenario (the
    cube, the tube and the tools placed at random, seeded), on `workers` (default: one after the other in this
    process); the report. With `looks`, the first look of every episode that did not succeed is written into that
    folder as it finishes."""
    files = hypothesis_files(hypothesis)
    several = len(files) > 1
    spaces = [VersionSpace.from_file(path) for _, path in files]

    def done(k: int, episode: list[tuple[dict, bytes | None]]) -> None:
        for m, ((label, _), (row, first_look)) in enumerate(zip(files, episode, strict=True)):
            if looks is not None and first_look is not None:
                (Path(looks) / first_look_name(k, m if several else None)).write_bytes(first_look)
            progress(episode_line(row, episodes, f"{label}: " if several else ""))

    text = scenario_text(LoadScenario(scenario_file))
    results = (workers or Workers(1)).map(evaluation_episode,
                                          [([s.term for s in spaces], text, seed, k, time_limit)
                                           for k in range(episodes)], done=done)
    identity = {"scenario": Path(scenario_file).name, "scenario_sha256": file_digest(Path(scenario_file)),
                "seed": seed, "time_limit_s": time_limit}
    models = []
    for m, (label, path) in enumerate(files):
        rows = [episode[m][0] for episode in results]
        models.append({"hypothesis": label, "hypothesis_sha256": file_digest(path), "episodes": rows,
                       **summarize(rows)})
    if not several:
        return {**identity, **models[0]}
    pooled = summarize([row for model in models for row in model["episodes"]])
    return {**identity, "hypothesis": Path(hypothesis).name, "models": models, "pooled": pooled}
