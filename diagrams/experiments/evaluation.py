"""Evaluation of a learned hypothesis on fresh random configurations: each episode selects its tool by the
learned version space and its pose by the constraint solver, and physics judges it.

Episode k runs configuration seed * 1000 + k (diagrams/experiments/randomize.py's workable_scenario: a layout the
right arm can work in), whichever worker runs it and whenever, so the report is the same for any number of
workers (diagrams/experiments/parallel.py). Per episode it gives the tool the version space chose (perception's
id), the tool's shape (the scenario's name for it, read for the report only: the robot is never told it) and the
hook, the cube's side and depth, the outcome and the reason. Over all episodes: the successes; the failures,
where the plan ran and physics said no (the model was wrong); the errors, where the episode could not be carried
out (no tool to choose, no plan, an IK failure, a lost detection, the time limit); the unreachable ones, a layout
whose cube the arm cannot take out with any tool at hand (diagrams/experiments/reach.py), where the episode did
not succeed: neither the model's failure nor its error. When no tool at hand satisfies h_g the model refuses.
Physics checks every refusal and every failure: each hook on the cube's side is tried, placed behind the cube
whatever its end. If none takes the cube out, the episode is 'no_tool': the layout is beyond the tools at hand,
whatever the model says. If one does, a refusal is a failure of the model (too specific), and a failure stays
one. Then the success rate over all episodes, and over the workable ones (neither unreachable nor 'no_tool'),
each with its Wilson 95 % interval. The report holds no path and no wall time, so the same hypothesis, scenario
and seed give the same file, bit for bit. Beside it, every episode that did not succeed leaves its first look
(first_look_name): the global camera's image the tool was chosen from, marked with what perception reported, the
chosen tool and its hook (diagrams/experiments/overlay.py).
"""

import math
from collections.abc import Callable
from pathlib import Path
from statistics import NormalDist

from diagrams.experiments.episode import Choice, EpisodeRun, NoChoice
from diagrams.experiments.overlay import global_overlay, png_bytes
from diagrams.experiments.parallel import Workers, scenario_from_text, scenario_text
from diagrams.experiments.randomize import workable_scenario
from diagrams.experiments.reach import PLACEMENT_HYPOTHESIS, ArmReach
from diagrams.experiments.results import file_digest
from diagrams.experiments.teacher import scenario_tool_of
from diagrams.experiments.version_space import LearningError, VersionSpace
from diagrams.scenario_loading import LoadScenario

Z_95 = NormalDist().inv_cdf(0.975)  # 1.95996...
OUTCOMES = ("success", "failure", "error", "unreachable", "no_tool")
REFUSED = "refused"  # the version space's choice when no tool at hand satisfies h_g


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


def first_look_name(episode: int) -> str:
    """The file of an episode's first look, marked, beside evaluation.json."""
    return f"episode_{episode:03d}_first_look.png"


def version_space_chooser(space: VersionSpace, chosen: list):
    """The choice of the version space's highest-ranked tool in the first look that satisfies h_g, with h_g's
    conditions and h_s's placement as the tool_pose hypothesis; the choice (tool, hook, ...), or REFUSED when no
    tool satisfies h_g (the model refuses: the episode ends before it starts), is appended to `chosen`."""
    def choose(states, abstract) -> Choice:
        choice = space.select_tool(abstract, []) if states.valid else None
        if choice is None:
            raise NoChoice(states.reason or "no tool to select")
        if not choice.satisfies_hg:
            chosen.append(REFUSED)
            raise NoChoice("no tool at hand satisfies h_g")
        chosen.append(choice)
        return Choice(choice.tool, choice.hook, space.experiment_hypothesis())
    return choose


def hooks_on_the_cubes_side(abstract) -> list[tuple[str, str]]:
    """(tool, hook) for every hook the first look shows on the side of the tube the cube lies against."""
    facts = {(t.name, t.args) for t in abstract}
    sides = [args[2] for name, args in facts if name == "in_tube_side"]
    tools = {args[1]: args[0] for name, args in facts if name == "handle"}
    return sorted((tools[args[0]], args[1]) for name, args in facts
                  if name == "attached_side" and args[0] in tools and args[2] in sides)


def hook_that_works(configuration, abstract, time_limit: float) -> tuple[tuple[str, str] | None, list[str]]:
    """Whether some tool at hand takes the cube out, by physics: each hook on the cube's side is tried, placed
    behind the cube whatever its end (diagrams/experiments/reach.py's PLACEMENT_HYPOTHESIS), until one does. That
    (tool, hook) or None, and the outcome of each one tried."""
    tried = []
    for tool, hook in hooks_on_the_cubes_side(abstract):
        run = EpisodeRun(configuration, choose=lambda states, abstract, tool=tool, hook=hook: Choice(
            tool, hook, PLACEMENT_HYPOTHESIS))
        outcome = run.run(time_limit)
        run.close()
        if outcome.result == "success":
            return (tool, hook), tried
        tried.append(f"{hook}: {outcome.result}")
    return None, tried


def checked(result: str, reason: str, configuration, abstract, time_limit: float) -> tuple[str, str]:
    """A refusal or a failure, checked by physics (hook_that_works): where no tool at hand takes the cube out, it
    is 'no_tool' (the layout is beyond the tools, whatever the model says); where one does, a refusal was a
    failure of the model (too specific), and a failure stays one."""
    works, tried = hook_that_works(configuration, abstract, time_limit)
    if works is None:
        return "no_tool", f"{reason}; no hook on the cube's side takes the cube out ({'; '.join(tried) or 'none'})"
    return "failure", f"{reason}; but {works[0]} with its hook {works[1]} takes the cube out"


def configuration_of(scenario, seed: int, episode: int, reach: ArmReach | None = None):
    """Episode k's layout: one the right arm can work in, or whose cube it cannot take out with any tool at hand."""
    return workable_scenario(scenario, layout_seed(seed, episode), reach, out_of_reach=True)


def evaluation_episode(space_term, scenario_yaml: str, seed: int, episode: int,
                       time_limit: float) -> tuple[dict, bytes | None]:
    """One episode of the evaluation: its configuration, run and judged; the report's row for it and, if it did
    not succeed, its first look marked (PNG). A pure function of its arguments, so that it can run in any worker,
    and again if a worker dies."""
    scenario = scenario_from_text(scenario_yaml)
    reach = ArmReach(scenario)
    configuration = configuration_of(scenario, seed, episode, reach)
    chosen = []
    run = EpisodeRun(configuration, choose=version_space_chooser(VersionSpace(space_term), chosen))
    outcome = run.run(time_limit)
    run.close()
    result, reason = outcome.result, outcome.reason
    if chosen == [REFUSED] or result == "failure":
        result, reason = checked(result, reason, configuration, run.first_look[1], time_limit)
    if result not in ("success", "no_tool") and reach.reach(configuration).out_of_reach:
        result = "unreachable"
        reason = (f"the arm cannot take out a cube {configuration.cube.depth:.3f} m deep against the "
                  f"{configuration.cube.side} wall with any tool at hand ({outcome.result}: {outcome.reason})")
    placement = scenario_tool_of(configuration, outcome.tool, run.first_look[0]) if outcome.tool else None
    hook = outcome.placed_hook or (chosen[0].hook if chosen and chosen[0] != REFUSED else None)
    first_look = None
    if result != "success" and run.first_image is not None:
        first_look = png_bytes(global_overlay(run.first_image, run.first_look[0].objects, configuration,
                                              outcome.tool, hook))
    return {"episode": episode, "layout_seed": layout_seed(seed, episode), "tool": outcome.tool,
            "shape": placement.shape if placement else None, "hook": hook,
            "cube": {"side": configuration.cube.side, "depth": configuration.cube.depth},
            "tube_yaw_deg": configuration.tube.yaw_deg, "outcome": result, "reason": reason}, first_look


def episode_line(row: dict, episodes: int) -> str:
    cube = row["cube"]
    return (f"episode {row['episode'] + 1:3d}/{episodes}: tool {row['tool'] or '-'} ({row['shape'] or '-'}, hook "
            f"{row['hook'] or '-'})  cube {cube['side']:<5} {cube['depth']:.3f} m  tube {row['tube_yaw_deg']:+4.0f} "
            f"deg  {row['outcome']:<7} ({row['reason']})")


def summarize(rows: list[dict]) -> dict:
    """The totals of a report: successes, failures (the model was wrong), errors (execution went wrong) and
    unreachable episodes (the arm could not take the cube out with any tool at hand), the success rate over all
    episodes and its Wilson 95 % interval."""
    counts = {outcome: sum(r["outcome"] == outcome for r in rows) for outcome in OUTCOMES}
    low, high = wilson_interval(counts["success"], len(rows))
    # The episodes some tool at hand can take the cube out in: neither unreachable nor rightly refused.
    workable = len(rows) - counts["unreachable"] - counts["no_tool"]
    low_w, high_w = wilson_interval(counts["success"], workable)
    return {"successes": counts["success"], "failures": counts["failure"], "errors": counts["error"],
            "unreachable": counts["unreachable"], "no_tool": counts["no_tool"],
            "success_rate": counts["success"] / len(rows) if rows else 0.0, "success_rate_wilson95": [low, high],
            "workable": workable, "success_rate_workable": counts["success"] / workable if workable else 0.0,
            "success_rate_workable_wilson95": [low_w, high_w]}


def evaluate(hypothesis_file: Path, scenario_file: Path, episodes: int, seed: int, workers: Workers | None = None,
             progress: Callable[[str], None] = print, time_limit: float = 60.0, looks: Path | None = None) -> dict:
    """Runs the learned model on `episodes` fresh configurations of the scenario (the cube, the tube and the tools
    placed at random, seeded), on `workers` (default: one after the other in this process); the report. With
    `looks`, the first look of every episode that did not succeed is written into that folder as it finishes."""

    def done(k: int, episode: tuple[dict, bytes | None]) -> None:
        row, first_look = episode
        if looks is not None and first_look is not None:
            (Path(looks) / first_look_name(k)).write_bytes(first_look)
        progress(episode_line(row, episodes))

    path = Path(hypothesis_file)
    if not path.is_file():
        raise LearningError(f"--hypothesis: {str(path)!r} does not exist")
    text = scenario_text(LoadScenario(scenario_file))
    space = VersionSpace.from_file(path)
    rows = [row for row, _ in (workers or Workers(1)).map(
        evaluation_episode, [(space.term, text, seed, k, time_limit) for k in range(episodes)], done=done)]
    return {"hypothesis": path.name, "hypothesis_sha256": file_digest(path), "scenario": Path(scenario_file).name,
            "scenario_sha256": file_digest(Path(scenario_file)), "seed": seed, "time_limit_s": time_limit,
            "episodes": rows, **summarize(rows)}
