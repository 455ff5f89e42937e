"""Episodes with the tube and the tools turned, judged by physics: the tube yawed +-30 degrees with the
cube against either wall, tools turned, a long hook, a middle hook with a shallow cube, a rake. Three run in CI,
the others are marked slow (`pytest -m slow` runs them); each takes about 10 s of simulated time."""

import math

import pytest

from diagrams.experiments.episode import EpisodeRun
from diagrams.experiments.teacher import tool_chooser
from systems.messages import wrap_angle

from support.rotated_layouts import ROTATED_EPISODES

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
