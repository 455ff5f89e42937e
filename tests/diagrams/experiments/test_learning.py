"""The learner (issue 6): its pieces alone, bad input, and a whole learning run on the short scenario, which
must converge, learn that the hook goes at the back on the cube's side, and give the same result.json when it
is interrupted after its third trial and run again."""

import json
import shutil

import cv2
import pytest

from diagrams.apps.report import attempts
from diagrams.experiments.learning import (
    DEMONSTRATION,
    LearningError,
    LearningRun,
    LearningSettings,
    cube_after,
    settled_states,
    trailing_repeats,
)
from diagrams.experiments.results import from_json, to_json
from diagrams.scenario import MODELS_DIR, LoadScenario, ScenarioError
from systems.messages import Term

SHORT = MODELS_DIR / "scenarios" / "short.yaml"


class Interrupted(Exception):
    pass


def interrupt_after(trials: int):
    """A progress printer that stops the run once `trials` trials are finished, as Ctrl-C would."""
    def progress(line: str) -> None:
        if line.startswith("trial") and int(line.split()[1].rstrip(":")) >= trials:
            raise Interrupted(line)
    return progress


def test_cube_moves_to_the_other_wall_after_each_success_at_a_seeded_depth():
    assert [cube_after(0, k, "left")[0] for k in range(4)] == ["left", "right", "left", "right"]
    assert cube_after(3, 2, "left") == cube_after(3, 2, "left")
    assert cube_after(3, 2, "left") != cube_after(4, 2, "left")
    assert all(0.04 <= cube_after(s, 1, "right")[1] <= 0.12 for s in range(20))


def test_only_the_repeats_of_the_trial_under_way_count():
    labels = ["none", "negative", "repeat", "positive", "repeat", "repeat"]
    assert trailing_repeats([{"label": label} for label in labels]) == 2
    assert trailing_repeats([{"label": label} for label in labels[:4]]) == 0


def test_terms_survive_json():
    term = Term("clause", (Term("tool_pose", ("h", "k", "cube", "tube")), [Term("touching", ("k", "cube", "back"))],
                           [Term("-", ("h", "handle")), Term("-", ("left", Term("value", ("side",))))]))
    assert from_json(json.loads(json.dumps(to_json(term)))) == term


def test_settled_states_keep_what_was_seen_at_rest():
    a, b, c = (Term("in_tube", ("cube", "tube")),), (Term("touching", ("k", "cube", "front")),), ()
    trace = [(0.0, a, True), (0.05, a, True), (0.1, b, False), (0.15, c, True), (0.2, c, True)]
    assert settled_states(trace) == [list(a), list(c)]


def test_an_output_folder_holding_another_runs_results_is_refused(tmp_path):
    scenario = LoadScenario(SHORT)
    out = tmp_path / "run"
    out.mkdir()
    (out / "result.json").write_text(json.dumps({"identity": {"scenario": "other.yaml", "seed": 7}}))
    with pytest.raises(LearningError, match=r"holds another run's results \(scenario 'other.yaml', seed 7\)"):
        LearningRun(scenario, SHORT, 0, out).run()
    assert json.loads((out / "result.json").read_text())["identity"]["seed"] == 7  # untouched


def test_an_output_folder_with_other_files_is_refused(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(LearningError, match="holds files but no result.json"):
        LearningRun(LoadScenario(SHORT), SHORT, 0, tmp_path).run()


def test_a_teacher_tool_that_does_not_exist_is_refused_at_load(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SHORT.read_text().replace("teacher_tool: tool_a", "teacher_tool: tool_z"))
    with pytest.raises(ScenarioError, match="teacher_tool: 'tool_z' is not one of the tools"):
        LoadScenario(bad)


SETTINGS = LearningSettings(consecutive_successes=3, max_trials=10)


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    """The short scenario learned uninterrupted, and again interrupted after trial 3 and resumed."""
    scenario = LoadScenario(SHORT)
    whole = tmp_path_factory.mktemp("whole")
    LearningRun(scenario, SHORT, 0, whole, SETTINGS, progress=lambda line: None).run()
    resumed = tmp_path_factory.mktemp("resumed")
    with pytest.raises(Interrupted):
        LearningRun(scenario, SHORT, 0, resumed, SETTINGS, progress=interrupt_after(3)).run()
    assert len(json.loads((resumed / "result.json").read_text())["trials"]) == 3
    lines = []
    LearningRun(scenario, SHORT, 0, resumed, SETTINGS, progress=lines.append).run()
    assert lines[0].startswith("resuming after trial 3")
    return whole, resumed


def test_learning_converges_and_hg_requires_a_back_hook_on_the_cubes_side(learned):
    whole, _ = learned
    result = json.loads((whole / "result.json").read_text())
    summary = result["summary"]
    assert summary["converged"], summary
    assert [t["outcome"] for t in result["trials"][-3:]] == ["success"] * 3
    hg = summary["final_hg"]
    assert "attached_end(Handle, Hook, back)" in hg
    assert "attached_side(Handle, Hook, Side)" in hg and "in_tube_side(Cube, Tube, Side)" in hg
    assert summary["final_hs_size"] < summary["initial_hs_size"]
    assert (whole / "hypothesis.pl").read_text().count("tool_pose") >= 2
    assert (whole / "learning_curve.png").stat().st_size > 10_000


def test_each_attempt_leaves_the_first_look_it_chose_from(learned):
    whole, resumed = learned
    result = json.loads((whole / "result.json").read_text())
    names = [DEMONSTRATION] + [name for name, _ in attempts(result)]
    for folder in (whole, resumed):
        for name in names:
            image = cv2.imread(str(folder / f"{name}_selection.png"))
            assert image is not None and image.shape == (600, 800, 3), (folder, name)


def test_a_run_interrupted_after_its_third_trial_ends_with_the_same_result(learned):
    whole, resumed = learned
    assert (resumed / "result.json").read_bytes() == (whole / "result.json").read_bytes()
    assert (resumed / "hypothesis.pl").read_bytes() == (whole / "hypothesis.pl").read_bytes()


def test_a_finished_run_run_again_changes_nothing(learned, tmp_path):
    whole, _ = learned
    copy = tmp_path / "again"
    shutil.copytree(whole, copy)
    LearningRun(LoadScenario(SHORT), SHORT, 0, copy, SETTINGS, progress=lambda line: None).run()
    assert (copy / "result.json").read_bytes() == (whole / "result.json").read_bytes()
