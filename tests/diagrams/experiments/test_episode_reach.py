"""A whole episode of the reach task, judged by physics: the teacher's tool brings the cube within reach, and what
the robot watched shows the drag as the one change no action it knows explains."""

import pytest

from diagrams.experiments.episode import EpisodeRun
from diagrams.experiments.segmentation import demonstration_example
from diagrams.experiments.teacher import tool_chooser
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from systems.messages import Term

REACH = MODELS_DIR / "scenarios" / "reach.yaml"


@pytest.fixture(scope="module")
def teacher():
    scenario = LoadScenario(REACH)
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, None))
    outcome = run.run(time_limit=40.0)
    run.close()
    return scenario, run, outcome


def test_the_teachers_tool_brings_the_cube_within_reach(teacher):
    scenario, _, outcome = teacher
    assert outcome.result == "success", outcome.reason
    assert outcome.plan_status == "complete"
    assert [a.name for a in outcome.actions] == ["find_tool", "grip_tool", "position_tool", "pull_cube",
                                                 "move_tool_away", "ungrip_tool"]
    assert outcome.actions[2].args[3] == "zone"
    assert outcome.fixture_moved < 0.02
    # Physics: the cube's centre came towards the robot, into the zone.
    assert outcome.cube_end[0] < outcome.cube_start[0] - 0.1
    assert "against_wall(cube, left)" in outcome.abstract_state_before_pull
    assert "touching(tool_1_hook_1, cube, back)" in outcome.abstract_state_before_pull


def test_the_demonstration_shows_the_drag_as_the_new_action(teacher):
    scenario, run, _ = teacher
    action, use, example = demonstration_example(scenario.task, run.trace, "tool_1")
    assert Term("within_reach", ("cube", "zone")) in action.add
    assert Term("out_of_reach", ("cube", "zone")) in action.delete
    assert use.hook == "tool_1_hook_1"
    head, body, _ = example.args
    assert head == Term("tool_pose", (use.handle, use.hook, "cube", "zone"))
    assert Term("against_wall", ("cube", "left")) in body
