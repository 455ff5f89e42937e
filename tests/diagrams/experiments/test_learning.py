"""The learner: its pieces alone, bad input, and a whole learning run on the short scenario, which
must converge, learn that the hook goes at the back on the cube's side, and give the same result.json when it is
interrupted after its third trial and run again."""

import json
import shutil

import cv2
import pytest

from diagrams.apps.report import attempts
from diagrams.experiments.configurations import Place, configurations, imagined_record, learning_layout
from diagrams.experiments.episode import EpisodeRun
from diagrams.experiments.learning import DEMONSTRATION, LearningRun, LearningSettings, without_candidates
from diagrams.experiments.learning_result import Demonstration, LearningResult, Selection, Trial
from diagrams.experiments.reach import layout_record
from diagrams.experiments.segmentation import example_of, hook_that_pulled
from diagrams.experiments.teacher import tool_chooser
from diagrams.experiments.version_space import (
    Bounds,
    Candidate,
    LearningError,
    Option,
    Use,
    VersionSpace,
    candidates,
    new_action,
)
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from systems.messages import Term
from systems.translator import abstract_state_of

from support.records import CUBE_LEFT, HOOK_LEFT_BACK, HOOK_LEFT_FRONT, lit, record, tool

SHORT = MODELS_DIR / "scenarios" / "short.yaml"
DEFAULT = MODELS_DIR / "scenarios" / "default.yaml"
REACH = MODELS_DIR / "scenarios" / "reach.yaml"


class Interrupted(Exception):
    pass


def interrupt_after(trials: int):
    """A progress printer that stops the run once `trials` trials are finished, as Ctrl-C would."""
    def progress(line: str) -> None:
        if line.startswith("trial") and int(line.split()[1].rstrip(":")) >= trials:
            raise Interrupted(line)
    return progress


def test_the_cube_can_be_put_against_either_wall_shallow_or_deep_the_current_place_first():
    places = configurations("tube", 3, Place("right", 0.08))
    assert places[0] == ("right", 0.08) and len(places) == 5
    assert {place.side for place in places} == {"left", "right"}
    depths = sorted({place.depth for place in places[1:]})
    assert 0.04 <= depths[0] <= 0.09 and 0.11 <= depths[1] <= 0.125
    assert configurations("tube", 3, Place("right", 0.08)) == places
    assert configurations("tube", 4, Place("right", 0.08)) != places


def test_seeds_draw_whole_layouts_and_seed_0_is_the_scenario():
    scenario = LoadScenario(SHORT)
    assert learning_layout(scenario, 0) is scenario
    layouts = [learning_layout(scenario, seed) for seed in (1, 2, 3)]
    places = [[(t.x, t.y) for t in layout.tools] + [(layout.tube.mouth_x, layout.tube.center_y)]
              for layout in layouts]
    assert len({tuple(p) for p in places}) == 3
    assert [(t.x, t.y) for t in learning_layout(scenario, 2).tools] == places[1][:-1]  # the same seed: the same


def test_a_seed_draws_a_layout_where_the_teacher_can_take_its_tool_by_the_end_away_from_its_hook():
    """Seed 16's first workable draw put the teacher's tool where the arm could take it only by its hook's end
    (the demonstration failed: no joint angles over its grasp point). The layout is drawn on, and the
    demonstration takes the cube out."""
    scenario = learning_layout(LoadScenario(DEFAULT), 16)
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, scenario.teacher_tool))
    outcome = run.run(time_limit=40.0)
    run.close()
    assert outcome.result == "success", outcome.reason
    assert outcome.gripped_handle.endswith("_grasp_1")


def test_the_robot_imagines_the_cube_at_another_place_in_the_tube_it_sees():
    seen = record(cube=CUBE_LEFT)
    imagined = imagined_record("tube", seen, Place("right", 0.12))
    cube, tube = imagined.by_id("cube").world_box(), seen.by_id("tube")
    free = tube.part_in_world(tube.free_space)
    assert cube.y_min == pytest.approx(free.y_min) and cube.x_min == pytest.approx(free.x_min + 0.12)
    assert [o.id for o in imagined.objects] == [o.id for o in seen.objects]


def test_a_positive_example_is_about_the_hook_that_took_the_cube_out():
    """A T planned with its right hook for a cube on the right: the placement pushed the cube to the left wall,
    where its left hook was behind it and pulled it out. The example is the left hook's."""
    pre = [lit("hook", "tool_1", "tool_1_hook_1"), lit("hook", "tool_1", "tool_1_hook_2"),
           lit("in_tube_side", "cube", "tube", "left"), lit("touching", "tool_1_hook_1", "cube", "back")]
    assert hook_that_pulled(pre, "tool_1", "tool_1_hook_2") == "tool_1_hook_1"
    assert hook_that_pulled([lit("gripper_empty"), *pre], "tool_1") == "tool_1_hook_1"  # an atom literal too
    assert hook_that_pulled(pre, "tool_1", "tool_1_hook_1") == "tool_1_hook_1"
    assert hook_that_pulled(pre, "tool_2", "tool_2_hook_1") is None  # another tool's hook is not this tool's
    # No hook seen against the cube's back: the state does not say which did the work (the trial gives no example).
    assert hook_that_pulled(pre[:-1], "tool_1", "tool_1_hook_2") is None

def test_in_the_reach_task_the_experimenter_puts_the_wall_at_the_cubes_other_side():
    """The places are the wall's two sides, the cube where it is; imagined at the right, as perception measured the
    zone, the cube and the wall, the robot expects the wall against the cube's right face."""
    assert configurations("reach", 3, Place("left", 0.10)) == [Place("left", 0.10), Place("right", 0.10)]
    seen = layout_record(LoadScenario(REACH))
    assert lit("against_wall", "cube", "left") in abstract_state_of("reach", seen)
    imagined = imagined_record("reach", seen, Place("right", 0.10))
    state = abstract_state_of("reach", imagined)
    assert lit("against_wall", "cube", "right") in state and lit("out_of_reach", "cube", "zone") in state
    assert imagined.by_id("cube").pose == pytest.approx(seen.by_id("cube").pose)
    assert [o.id for o in imagined.objects] == [o.id for o in seen.objects]


def test_the_new_action_gives_every_literal_as_a_term_atoms_too():
    """Prolog gives an atom literal (gripper_empty) as a plain string; the new action's literals are Terms, as the
    translator's are, so that segmentation reads them by name (held-out seed 115's demonstration held one)."""
    before = [lit("cube", "cube"), lit("tube", "tube"), lit("in_tube", "cube", "tube"), lit("gripper_empty")]
    after = [lit("cube", "cube"), lit("tube", "tube"), lit("out_of_tube", "cube", "tube"), lit("gripper_empty")]
    action = new_action("tube", [before, after])
    assert Term("gripper_empty") in action.pre and action.add == (lit("out_of_tube", "cube", "tube"),)
    assert all(isinstance(literal, Term) for part in (action.pre, action.add, action.delete) for literal in part)


def test_after_k_successes_the_experiment_tests_a_literal_of_hs_not_in_hg():
    """From a demonstration with the left hook at the back, h_g is `true`: a front hook on the cube's side, held by
    the end away from it (grasp 1), satisfies it and violates only attached_end(Handle, Hook, back), which the
    experiment then tests; held by the hook's end (grasp 2) the hook is at the back but on the right."""
    placed = record(cube=CUBE_LEFT, tools=(tool("tool_1", **HOOK_LEFT_BACK, dx=0.04, dy=0.2375),), held="tool_1")
    before = abstract_state_of("tube", placed)
    assert lit("touching", "tool_1_hook_1", "cube", "back") in before
    demonstrated = Use("tool_1", "tool_1_grasp_1", "tool_1_hook_1")
    space = VersionSpace.from_demonstration(example_of("tube", before, demonstrated))
    seen = abstract_state_of("tube", record(cube=CUBE_LEFT, tools=(tool("tool_2", **HOOK_LEFT_FRONT),)))
    options = [Option(Place("left", 0.08).term(), candidates("tube", seen))]
    experiment = space.choose_experiment(options, [], 3, 3)
    assert [c.use.handle for c in options[0].candidates] == ["tool_2_grasp_1", "tool_2_grasp_2"]
    assert (experiment.use, experiment.how) == (Use("tool_2", "tool_2_grasp_1", "tool_2_hook_1"), "test")
    assert Place.of_term(experiment.config) == ("left", 0.08)
    assert experiment.tested == ("attached_end(Handle, Hook, back)",)
    assert not space.converged(options)  # the front hook still tells h_s from h_g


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
    assert all(u["reason"] in ("no_candidate_violates", "violating_it_also_violates_hg") for u in summary["untested"])
    assert result["demonstration"]["new_action"]["add"] == ["out_of_tube(cube, tube)"]
    assert any(t.get("selection") == "test" and t["tested"] for t in result["trials"])
    hg = summary["final_hg"]
    assert "attached_side(Handle, Hook, Side)" in hg and "in_tube_side(Cube, Tube, Side)" in hg
    # Every tool at hand has its hook at the back in its own frame (tool_b, narrow_hook_right_front, is a left hook
    # at the back: docs/conventions.md, "Tool frame"); only held by its hook's end (grasp 2) is a hook at the front,
    # so that grasp is what tests attached_end, and learning keeps it.
    assert "attached_end(Handle, Hook, back)" in hg and summary["final_g"] == [hg]
    assert any(t["grasp_used"].endswith("_grasp_2") and t["label"] == "negative"
               and "attached_end(Handle, Hook, back)" in t["tested"] for t in result["trials"])
    assert not any("attached" in u["literal"] for u in summary["untested"])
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


def test_a_result_read_back_is_the_file_it_was_read_from(learned):
    whole, _ = learned
    text = (whole / "result.json").read_text()
    result = LearningResult.from_json(json.loads(text))
    assert json.dumps(result.to_json(), indent=1, sort_keys=True) + "\n" == text
    assert {t.label for t in result.trials} >= {"positive", "negative"} and result.converged is not None


def test_a_finished_run_run_again_changes_nothing(learned, tmp_path):
    whole, _ = learned
    copy = tmp_path / "again"
    shutil.copytree(whole, copy)
    LearningRun(LoadScenario(SHORT), SHORT, 0, copy, SETTINGS, progress=lambda line: None).run()
    assert (copy / "result.json").read_bytes() == (whole / "result.json").read_bytes()


def test_a_folder_left_by_a_failed_demonstration_can_be_learned_in_and_one_with_other_files_cannot(tmp_path):
    failed, other = tmp_path / "failed", tmp_path / "other"
    for folder in (failed, other):
        folder.mkdir()
        (folder / f"{DEMONSTRATION}_selection.png").write_bytes(b"the failed demonstration's first look")
    (other / "notes.txt").write_text("someone else's")
    assert LearningRun(LoadScenario(SHORT), SHORT, 0, failed, SETTINGS)._load_previous() is None
    with pytest.raises(LearningError, match=r"holds files but no result.json \(\['notes.txt'\]\)"):
        LearningRun(LoadScenario(SHORT), SHORT, 0, other, SETTINGS)._load_previous()


def test_convergence_does_not_wait_for_experiments_that_could_not_be_carried_out():
    bounds = Bounds("h_s.", "h_g.", 17, 0, ("h_g.",))
    demonstration = Demonstration(Use("tool_1", "tool_1_grasp_1", "tool_1_hook_1"), Place("left", 0.08), "success",
                                  9.0, {}, Term("example"), bounds)
    failing = Use("tool_1", "tool_1_grasp_2", "tool_1_hook_2")

    def trial(side, use, label):
        selection = Selection(use, 1, "exploit", ()) if use else None
        return Trial(1, Place(side, 0.07), label, "error", "", bounds, selection)
    result = LearningResult({}, demonstration, [trial("left", failing, "none"),
                                                trial("left", Use("tool_2", "tool_2_grasp_1", "tool_2_hook_1"),
                                                      "negative"),
                                                trial("right", None, "none")])
    failed = result.experiments_labelled(("none",))
    assert failed == [(("left", 0.07), failing)]

    uses = (Use("tool_1", "tool_1_grasp_1", "tool_1_hook_2"), failing, Use("tool_2", "tool_2_grasp_1", "tool_2_hook_1"))
    both = tuple(Candidate(use, Term("example", (use.tool,))) for use in uses)
    options = [Option(Place(side, 0.07).term(), both) for side in ("left", "right")]
    left, right = without_candidates(options, failed)
    assert left == Option(Place("left", 0.07).term(), (both[0], both[2]))  # the same hook in the other grasp stays
    assert right == options[1]  # it may be carried out against the other wall


@pytest.mark.slow
def test_the_same_learner_learns_the_reach_task(tmp_path):
    """reach.yaml, seed 0 (about 3 minutes): the demonstration's new action is the drag into the zone, a success with
    the wall at the cube's other side generalises the side, and h_g asks for a hook on the wall's side."""
    LearningRun(LoadScenario(REACH), REACH, 0, tmp_path, SETTINGS, progress=lambda line: None).run()
    result = json.loads((tmp_path / "result.json").read_text())
    summary = result["summary"]
    assert "within_reach(cube, zone)" in result["demonstration"]["new_action"]["add"]
    assert any(t["label"] == "positive" and t["cube"]["side"] != result["demonstration"]["cube"]["side"]
               for t in result["trials"])
    hg = summary["final_hg"]
    assert "against_wall(Cube, Side)" in hg and "attached_side(Handle, Hook, Side)" in hg
    assert "tube" not in hg
    assert summary["final_hs_size"] < summary["initial_hs_size"]
