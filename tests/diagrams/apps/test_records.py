"""The README's figures are the records' (docs/results/): each figure the README quotes is computed here from the
file its command wrote, and must stand in the README as written; and the records hang together (the evaluations
ran the hypothesis recorded beside them, on the scenarios named)."""

import json
import re
from pathlib import Path

import pytest

from diagrams.experiments.evaluation import wilson_interval
from diagrams.experiments.results import file_digest

ROOT = Path(__file__).resolve().parents[3]
RESULTS = ROOT / "docs" / "results"
README = (ROOT / "README.md").read_text()
# The concept the tube task's seeds should learn: a hook at the end away from the hand, on the cube's side.
CONCEPT = ("tool_pose(Handle, Hook, Cube, Tube) :-\n    attached_end(Handle, Hook, back),\n"
           "    attached_side(Handle, Hook, Side),\n    in_tube_side(Cube, Tube, Side).")


def record(name: str) -> dict:
    return json.loads((RESULTS / name).read_text())


def percent(rate: float) -> str:
    return f"{100 * rate:.0f}"


def learn_figure(result: dict) -> str:
    summary = result["summary"]
    return f"converged after {summary['trials_to_convergence']} trials"


def seeds_figure(summary: dict) -> str:
    seeds = summary["seeds"]
    whole = sum(s["converged"] and s["final_hg"] == CONCEPT for s in seeds)
    trials = summary["trials_to_convergence"]
    return (f"{trials['converged']} of {len(seeds)} seeds converged, {whole} of {len(seeds)} with the whole concept, "
            f"median {trials['median']:g} trials ({trials['min']}-{trials['max']})")


def evaluation_figure(evaluation: dict) -> str:
    successes, episodes = evaluation["successes"], evaluation["episodes_run"]
    low, high = wilson_interval(successes, episodes)
    return (f"{successes} of {episodes} episodes ({percent(successes / episodes)} %, Wilson {percent(low)}-"
            f"{percent(high)} %), {evaluation['counts']['error']} execution errors")


FIGURES = {
    "learn-default-seed0/result.json": learn_figure,
    "seeds-0-19/summary.json": seeds_figure,
    "seeds-100-119/summary.json": seeds_figure,
    "evaluate-default-seed41/evaluation.json": evaluation_figure,
    "evaluate-unseen-seed43/evaluation.json": evaluation_figure,
}


@pytest.mark.parametrize("name", FIGURES)
def test_the_readme_quotes_the_record_as_it_is(name):
    figure = FIGURES[name](record(name))
    assert figure in " ".join(README.split()), f"README.md does not say {figure!r} (docs/results/{name})"
    assert f"docs/results/{Path(name).parent}" in README


def test_the_evaluations_ran_the_recorded_hypothesis_on_the_scenarios_named():
    digest = file_digest(RESULTS / "learn-default-seed0" / "hypothesis.pl")
    for name, scenario in [("evaluate-default-seed41", "default.yaml"), ("evaluate-unseen-seed43", "unseen.yaml")]:
        evaluation = record(f"{name}/evaluation.json")
        assert evaluation["hypothesis_sha256"] == digest and evaluation["scenario"] == scenario
        assert evaluation["seed"] == int(re.search(r"seed(\d+)$", name).group(1))
    assert record("learn-default-seed0/result.json")["identity"]["scenario"] == "default.yaml"


def test_every_record_has_its_command_in_the_results_readme():
    index = (RESULTS / "README.md").read_text()
    for name in FIGURES:
        assert f"`{Path(name).parent}/`" in index
