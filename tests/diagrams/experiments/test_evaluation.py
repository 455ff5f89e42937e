"""Evaluation's report (issue 12): the Wilson interval against hand-computed values, failures kept apart from
errors, and every field of an episode on a short evaluation, with no path in the report."""

import json

import pytest

from diagrams.experiments.evaluation import OUTCOMES, configuration_of, evaluate, summarize, wilson_interval
from diagrams.scenario import MODELS_DIR, LoadScenario

from support.hypotheses import SHORT_HYPOTHESIS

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


def test_a_short_evaluation_reports_every_field_and_no_path(tmp_path):
    scenario = LoadScenario(SHORT)
    lines = []
    report = evaluate(SHORT_HYPOTHESIS, SHORT, episodes=1, seed=1, progress=lines.append, time_limit=2.0)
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
