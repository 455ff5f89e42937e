"""Evaluation of a learned hypothesis on fresh random configurations: each episode selects its tool by the
learned version space and its pose by the constraint solver, and physics judges it."""

from collections.abc import Callable
from pathlib import Path

from diagrams.experiments.episode import Choice, EpisodeRun, NoChoice
from diagrams.experiments.learning import LearningError, VersionSpace
from diagrams.experiments.randomize import randomized_scenario
from diagrams.scenario import Scenario


def version_space_chooser(space: VersionSpace):
    """The choice of the version space's highest-ranked tool in the first look, with h_g's conditions and h_s's
    placement as the tool_pose hypothesis."""
    def choose(states, abstract) -> Choice:
        choice = space.select_tool(abstract, []) if states.valid else None
        if choice is None:
            raise NoChoice(states.reason or "no tool to select")
        return Choice(choice.args[0], choice.args[1], space.experiment_hypothesis())
    return choose


def evaluate(hypothesis_file: Path, scenario: Scenario, episodes: int, seed: int,
             progress: Callable[[str], None] = print, time_limit: float = 60.0) -> dict:
    """Runs the learned model on `episodes` fresh configurations (the cube, the tube and the tools placed at
    random, seeded): each selects its tool by the version space and its pose by the constraint solver."""
    path = Path(hypothesis_file)
    if not path.is_file():
        raise LearningError(f"--hypothesis: {str(path)!r} does not exist")
    space = VersionSpace.from_file(path)
    rows = []
    for k in range(episodes):
        configuration = randomized_scenario(scenario, seed * 1000 + k)
        outcome = EpisodeRun(configuration, choose=version_space_chooser(space)).run(time_limit)
        if outcome.tool is None:
            row = {"episode": k, "cube": configuration.cube.side, "tool": None, "outcome": "error",
                   "reason": outcome.reason}
        else:
            hook = next((a.args[1] for a in outcome.actions if a.name == "position_tool"), None)  # the one placed
            row = {"episode": k, "cube": configuration.cube.side, "depth": configuration.cube.depth,
                   "tool": outcome.tool, "hook": hook, "outcome": outcome.result, "reason": outcome.reason}
        rows.append(row)
        progress(f"episode {k + 1}/{episodes}: cube {row['cube']:<5} tool {row['tool']}  {row['outcome']} "
                 f"({row['reason']})")
    successes = sum(r["outcome"] == "success" for r in rows)
    return {"hypothesis": str(path), "episodes": rows, "successes": successes,
            "success_rate": successes / episodes if episodes else 0.0}
