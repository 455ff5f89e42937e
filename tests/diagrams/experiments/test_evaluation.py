"""Evaluation: the Wilson interval against hand-computed values; what the experimenter proves of a layout before
anything runs (no_tool, unreachable) and nothing else; how a model's run is labelled, physics checks only ever
showing the model wrong; the rates over all episodes and over the possible ones; and every field of an episode on a
short evaluation, with no path in the report and the first look of an episode that did not succeed beside it."""

import dataclasses as dc
import json

import cv2
import pytest

from diagrams.experiments.episode import NoChoice
from diagrams.experiments.evaluation import (
    EXCLUDED,
    OUTCOMES,
    configuration_of,
    evaluate,
    feasible_choice,
    first_look_name,
    labelled,
    proof_of,
    summarize,
    version_space_chooser,
    wilson_interval,
)
from diagrams.experiments.reach import ArmReach, Way, layout_record
from diagrams.experiments.version_space import Use, VersionSpace
from diagrams.scenario import MODELS_DIR, ToolPlacement
from diagrams.scenario_loading import LoadScenario
from systems.translator import abstract_state_of

from support.hypotheses import SHORT_HYPOTHESIS
from support.records import CUBE_LEFT, HOOK_LEFT_BACK, HOOK_LEFT_FRONT, HOOK_RIGHT_BACK, record, tool

SHORT = MODELS_DIR / "scenarios" / "short.yaml"
DEFAULT = MODELS_DIR / "scenarios" / "default.yaml"


@pytest.mark.parametrize("successes, trials, expected", [
    # By hand, from Wilson's bounds in the other form: (2np + z^2 -+ z sqrt(z^2 + 4np(1-p))) / 2(n + z^2), z = 1.959964.
    (8, 10, (0.490162, 0.943318)),
    (0, 10, (0.0, 0.277533)),  # the upper bound is z^2 / (n + z^2)
    (10, 10, (0.722467, 1.0)),
    (50, 100, (0.403832, 0.596168)),
])
def test_the_wilson_interval_is_the_hand_computed_one(successes, trials, expected):
    assert wilson_interval(successes, trials) == pytest.approx(expected, abs=1e-6)


def test_the_headline_rate_is_over_all_episodes_and_only_proofs_leave_the_second():
    rows = [{"outcome": o} for o in ["success", "success", "failure", "refused", "error", "no_tool", "unreachable"]]
    summary = summarize(rows)
    assert summary["counts"] == {"success": 2, "failure": 1, "refused": 1, "error": 1, "no_tool": 1, "unreachable": 1}
    assert summary["success_rate"] == pytest.approx(2 / 7)
    assert summary["success_rate_wilson95"] == pytest.approx(list(wilson_interval(2, 7)))
    assert [(e["category"], e["count"]) for e in summary["excluded"]] == [("no_tool", 1), ("unreachable", 1)]
    assert all(e["reason"] == EXCLUDED[e["category"]] for e in summary["excluded"])
    assert summary["possible"] == 5 and summary["success_rate_possible"] == pytest.approx(2 / 5)
    assert summary["success_rate_possible_wilson95"] == pytest.approx(list(wilson_interval(2, 5)))


def never_checked():
    raise AssertionError("no physics check is due")


OTHER = Use("tool_b", "tool_b_grasp_1", "tool_b_hook_1")


def test_a_check_that_errs_leaves_a_refusal_a_refusal_not_no_tool():
    result, reason = labelled("error", "no tool at hand satisfies h_g", True, None,
                              lambda: (None, ["tool_b in grasp 1 with tool_b_hook_1: error"]))
    assert result == "refused" and "tool_b_hook_1: error" in reason


def test_a_refusal_where_another_way_works_is_a_failure_of_the_model():
    result, reason = labelled("error", "no tool at hand satisfies h_g", True, None, lambda: (OTHER, []))
    assert result == "failure" and "but tool_b in grasp 1 with tool_b_hook_1 takes the cube out" in reason


def test_a_failure_stays_a_failure_whatever_the_checks_find():
    assert labelled("failure", "the cube stayed", False, None, lambda: (None, []))[0] == "failure"
    assert labelled("failure", "the cube stayed", False, None, lambda: (OTHER, []))[0] == "failure"


def test_an_error_of_the_robot_is_an_error_and_is_not_checked():
    # a perception miss of the cube's side makes the model refuse, or the episode err; neither is ever no_tool
    assert labelled("error", "perception: no cube found", False, None, never_checked) == \
        ("error", "perception: no cube found")
    assert labelled("error", "no tool at hand satisfies h_g", True, None, lambda: (None, []))[0] == "refused"


def test_only_a_proof_before_anything_ran_leaves_the_denominator():
    proof = ("no_tool", "no way")
    assert labelled("error", "IK", False, proof, never_checked)[0] == "no_tool"
    result, reason = labelled("success", "the cube left the tube", False, proof, never_checked)
    assert result == "success" and "proved impossible" in reason  # physics decides; the row shows the wrong proof


def left_hooks_only(cube_side: str):
    """The default scene with only its left hooks at the back (in their own frames) on the table."""
    scenario = LoadScenario(DEFAULT)
    tools = [ToolPlacement(name="tool_a", shape="narrow_hook_left_back", x=0.60, y=-0.30),
             ToolPlacement(name="tool_b", shape="hook_left_back", x=0.60, y=-0.44)]
    return LoadScenario(DEFAULT, {"tools": tools, "teacher_tool": "", "cube": dc.replace(scenario.cube,
                                                                                         side=cube_side)})


def test_a_layout_with_only_left_hooks_and_the_cube_on_the_right_is_no_tool_before_anything_runs():
    layout = left_hooks_only("right")
    reach = ArmReach(layout).reach(layout_record(layout))
    category, reason = proof_of(reach)
    assert category == "no_tool" and "grasp 2 with tool_a_hook_1" in reason
    # in grasp 1 the hooks are on the left; held by their hooks' ends, at the front: the solver cannot put one
    # behind the cube before the back wall
    assert all(w.geometry for w in reach.ways)
    assert proof_of(ArmReach(layout).reach(layout_record(left_hooks_only("left")))) is None


def test_the_model_refuses_when_no_use_at_hand_satisfies_h_g():
    """h_g (short.yaml's): a hook at the back on the cube's side. With the cube on the left, only a right hook at
    the back (in grasp 2 at the front) and a left one at the front (in grasp 2 at the back, on the right) are at
    hand."""
    space = VersionSpace.from_file(SHORT_HYPOTHESIS)
    reach = ArmReach(LoadScenario(DEFAULT))
    seen = record(cube=CUBE_LEFT, tools=(tool("tool_1", **HOOK_RIGHT_BACK), tool("tool_2", **HOOK_LEFT_FRONT)))
    chosen = []
    with pytest.raises(NoChoice, match="no tool at hand satisfies h_g"):
        version_space_chooser("tube", space, reach, chosen)(seen, abstract_state_of("tube", seen))
    assert chosen == [None]


class SolverDrops:
    """The robot's own reach where the solver cannot keep the hypothesis for `dropped`'s tool (the arm could carry
    its pose out), and keeps it for every other use."""

    def __init__(self, dropped: str):
        self.dropped, self.asked = dropped, []

    def way(self, states, use, hypothesis):
        self.asked.append(use.tool)
        return Way(use, "the solver cannot keep touching(Hook, Cube, back)" if use.tool == self.dropped else "", "")


def test_the_robot_passes_over_a_use_whose_pose_its_solver_cannot_keep_the_hypothesis_for():
    """Two left hooks at the back for a cube on the left: both satisfy G. The first ranked is passed over when the
    solver would drop a literal of h_s's placement for it, though the arm could carry the pose out."""
    space = VersionSpace.from_file(SHORT_HYPOTHESIS)
    seen = record(cube=CUBE_LEFT, tools=(tool("tool_1", **HOOK_LEFT_BACK), tool("tool_2", **HOOK_LEFT_BACK, dy=-0.2)))
    abstract = abstract_state_of("tube", seen)
    first = feasible_choice("tube", space, seen, abstract, SolverDrops(dropped=""))
    assert first.satisfies_hg
    reach = SolverDrops(dropped=first.use.tool)
    choice = feasible_choice("tube", space, seen, abstract, reach)
    assert choice.satisfies_hg and choice.use.tool != first.use.tool and reach.asked[0] == first.use.tool


def test_a_short_evaluation_reports_every_field_and_no_path(tmp_path):
    scenario = LoadScenario(SHORT)
    lines = []
    report = evaluate(SHORT_HYPOTHESIS, SHORT, episodes=1, seed=1, progress=lines.append, time_limit=2.0,
                      looks=tmp_path)
    (row,) = report["episodes"]
    configuration = configuration_of(scenario, 1, 0)
    assert row["cube"] == {"side": configuration.cube.side, "depth": configuration.cube.depth}
    assert row["tool"].startswith("tool_") and row["hook"].startswith(row["tool"] + "_hook_")
    assert row["grasp"] in (1, 2) and row["ways"] > 0
    # The shape is the scenario's name for the tool lying where perception saw the chosen one.
    assert row["shape"] in {t.shape for t in scenario.tools}
    assert row["outcome"] in OUTCOMES and row["reason"]
    assert row["outcome"] == "error" and "time limit of 2 s" in row["reason"]  # 2 s cannot finish the task
    assert report["counts"]["error"] == 1 and report["successes"] == 0
    assert report["success_rate_wilson95"] == pytest.approx([0.0, 0.793451], abs=1e-6)
    assert report["hypothesis"] == SHORT_HYPOTHESIS.name and report["scenario"] == "short.yaml"
    assert len(lines) == 1 and lines[0].startswith("episode   1/1: tool ")
    text = json.dumps(report)
    assert str(MODELS_DIR.parent) not in text and str(SHORT_HYPOTHESIS.parent) not in text
    assert "wall" not in text
    # The episode did not succeed: its first look, marked, is beside the report.
    assert [p.name for p in tmp_path.iterdir()] == [first_look_name(0)]
    assert cv2.imread(str(tmp_path / first_look_name(0))).shape == (600, 800, 3)
