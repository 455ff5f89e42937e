"""Evaluation's report: the Wilson interval against hand-computed values, failures kept apart from
errors, and every field of an episode on a short evaluation, with no path in the report and the first look of
an episode that did not succeed beside it."""

import json

import cv2
import pytest

from diagrams.experiments.episode import NoChoice
from diagrams.experiments.evaluation import (
    OUTCOMES,
    REFUSED,
    configuration_of,
    evaluate,
    first_look_name,
    hooks_on_the_cubes_side,
    summarize,
    version_space_chooser,
    wilson_interval,
)
from diagrams.experiments.version_space import VersionSpace
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from systems.translator import abstract_state_of

from support.hypotheses import SHORT_HYPOTHESIS
from support.records import CUBE_LEFT, HOOK_LEFT_BACK, HOOK_LEFT_FRONT, HOOK_RIGHT_BACK, T_BACK, record, tool

SHORT = MODELS_DIR / "scenarios" / "short.yaml"


@pytest.mark.parametrize("successes, trials, expected", [
    # By hand, from Wilson's bounds in the other form: (2np + z^2 -+ z sqrt(z^2 + 4np(1-p))) / 2(n + z^2), z = 1.959964.
    (8, 10, (0.490162, 0.943318)),
    (0, 10, (0.0, 0.277533)),  # the upper bound is z^2 / (n + z^2)
    (10, 10, (0.722467, 1.0)),
    (50, 100, (0.403832, 0.596168)),
])
def test_the_wilson_interval_is_the_hand_computed_one(successes, trials, expected):
    assert wilson_interval(successes, trials) == pytest.approx(expected, abs=1e-6)


def test_failures_are_kept_apart_from_errors_and_the_arms_reach():
    rows = [{"outcome": o} for o in ["success", "failure", "error", "success", "error", "error", "unreachable"]]
    summary = summarize(rows)
    assert (summary["successes"], summary["failures"], summary["errors"], summary["unreachable"]) == (2, 1, 3, 1)
    assert summary["success_rate"] == pytest.approx(2 / 7)
    assert summary["success_rate_wilson95"] == pytest.approx(list(wilson_interval(2, 7)))


def test_episodes_beyond_the_tools_at_hand_are_kept_apart_and_out_of_the_workable_rate():
    rows = [{"outcome": o} for o in ["success", "success", "failure", "no_tool", "unreachable", "error"]]
    summary = summarize(rows)
    assert (summary["no_tool"], summary["workable"]) == (1, 4)
    assert summary["success_rate"] == pytest.approx(2 / 6) and summary["success_rate_workable"] == pytest.approx(0.5)
    assert summary["success_rate_workable_wilson95"] == pytest.approx(list(wilson_interval(2, 4)))


def test_the_model_refuses_when_no_tool_at_hand_satisfies_h_g():
    """h_g (short.yaml's): a hook at the back on the cube's side. With the cube on the left, only a right hook and
    a front one are at hand."""
    space = VersionSpace.from_file(SHORT_HYPOTHESIS)
    seen = record(cube=CUBE_LEFT, tools=(tool("tool_1", **HOOK_RIGHT_BACK), tool("tool_2", **HOOK_LEFT_FRONT)))
    chosen = []
    with pytest.raises(NoChoice, match="no tool at hand satisfies h_g"):
        version_space_chooser(space, chosen)(seen, abstract_state_of(seen))
    assert chosen == [REFUSED]
    # With a hook at the back on the left among them, that one is chosen.
    seen = record(cube=CUBE_LEFT, tools=(tool("tool_1", **HOOK_RIGHT_BACK), tool("tool_2", **HOOK_LEFT_BACK)))
    choice = version_space_chooser(space, chosen := [])(seen, abstract_state_of(seen))
    assert (choice.tool, choice.hook) == ("tool_2", "tool_2_hook_1") and chosen[0] != REFUSED


def test_a_refusal_or_a_failure_is_checked_with_every_hook_on_the_cubes_side():
    seen = record(cube=CUBE_LEFT, tools=(tool("tool_1", **HOOK_RIGHT_BACK), tool("tool_2", **HOOK_LEFT_FRONT),
                                         tool("tool_3", **T_BACK)))
    assert hooks_on_the_cubes_side(abstract_state_of(seen)) == [("tool_2", "tool_2_hook_1"),
                                                                ("tool_3", "tool_3_hook_1")]


def test_a_short_evaluation_reports_every_field_and_no_path(tmp_path):
    scenario = LoadScenario(SHORT)
    lines = []
    report = evaluate(SHORT_HYPOTHESIS, SHORT, episodes=1, seed=1, progress=lines.append, time_limit=2.0,
                      looks=tmp_path)
    (row,) = report["episodes"]
    configuration = configuration_of(scenario, 1, 0)
    assert row["cube"] == {"side": configuration.cube.side, "depth": configuration.cube.depth}
    assert row["tool"].startswith("tool_") and row["hook"].startswith(row["tool"] + "_hook_")
    # The shape is the scenario's name for the tool lying where perception saw the chosen one.
    assert row["shape"] in {t.shape for t in scenario.tools}
    assert row["outcome"] in OUTCOMES and row["reason"]
    assert row["outcome"] == "error" and "time limit of 2 s" in row["reason"]  # 2 s cannot finish the task
    assert (report["successes"], report["failures"], report["errors"]) == (0, 0, 1)
    assert report["success_rate_wilson95"] == pytest.approx([0.0, 0.793451], abs=1e-6)
    assert report["hypothesis"] == SHORT_HYPOTHESIS.name and report["scenario"] == "short.yaml"
    assert len(lines) == 1 and lines[0].startswith("episode   1/1: tool ")
    text = json.dumps(report)
    assert str(MODELS_DIR.parent) not in text and str(SHORT_HYPOTHESIS.parent) not in text
    assert "wall" not in text
    # The episode did not succeed: its first look, marked, is beside the report.
    assert [p.name for p in tmp_path.iterdir()] == [first_look_name(0)]
    assert cv2.imread(str(tmp_path / first_look_name(0))).shape == (600, 800, 3)
