"""Episodes with the tube and the tools turned, judged by physics: the tube yawed +-30 degrees with the
cube against either wall, tools turned, a long hook, a middle hook with a shallow cube, a rake. Three run in CI,
the others are marked slow (`pytest -m slow` runs them); each takes about 10 s of simulated time. And, in CI, a
back-hook tool turned about half a turn, taken by its far end as the version space chooses."""

import math

import pytest

from diagrams.experiments.episode import EpisodeRun
from diagrams.experiments.evaluation import version_space_chooser
from diagrams.experiments.reach import ArmReach
from diagrams.experiments.teacher import scenario_tool_of, tool_chooser
from diagrams.experiments.version_space import VersionSpace
from systems.messages import grasp_of, wrap_angle

from support.hypotheses import SHORT_HYPOTHESIS
from support.rotated_layouts import ROTATED_EPISODES, rotated_layout

IN_CI = ("tube +30, cube left", "tube -30, cube right", "rotated tools (60 and 160 degrees)")
ACTIONS = ["find_tool", "grip_tool", "position_tool", "pull_cube", "move_tool_away", "ungrip_tool"]


@pytest.mark.parametrize("name", [name if name in IN_CI else pytest.param(name, marks=pytest.mark.slow)
                                  for name in ROTATED_EPISODES])
def test_a_rotated_episode_takes_the_cube_out(name):
    case = ROTATED_EPISODES[name]
    scenario = case.scenario()
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, case.tool), hypothesis=case.hypothesis)
    outcome = run.run(time_limit=40.0)
    assert outcome.result == "success", outcome.reason
    assert [a.name for a in outcome.actions] == ACTIONS
    assert outcome.fixture_moved < 0.02
    # The tool was placed along the tube's axis, its back end into the tube.
    assert abs(wrap_angle(outcome.pose["tool_pose"][2] - math.radians(scenario.tube.yaw_deg))) < math.radians(1.5)
    run.close()


def test_a_back_hook_tool_turned_about_half_a_turn_is_taken_by_its_far_end_as_the_version_space_chooses():
    """A left hook at the back, lying turned 165 degrees (its hook towards the robot), and a right hook at the back,
    square to the table, with the cube against the left wall. By h_g (a hook at the back on the cube's side) only
    the turned tool held by its far end (grasp 1, the end away from its hook) will do: the version space picks
    that tool and that end, the hand takes it there, turns it round and takes the cube out."""
    scenario = rotated_layout(0.0, "left", 0.06, [("hook_left_back", 0.60, -0.40, 165.0),
                                                   ("hook_right_back", 0.60, -0.55, 0.0)])
    space = VersionSpace.from_file(SHORT_HYPOTHESIS)
    chosen = []
    run = EpisodeRun(scenario, choose=version_space_chooser("tube", space, ArmReach(scenario), chosen))
    outcome = run.run(time_limit=40.0)
    (choice,) = chosen
    turned = scenario_tool_of(scenario, choice.use.tool, run.first_look[0])
    assert turned.name == "tool_a" and grasp_of(choice.use.handle)[1] == 1
    assert outcome.result == "success", outcome.reason
    assert outcome.gripped_handle == choice.use.handle
    run.close()
