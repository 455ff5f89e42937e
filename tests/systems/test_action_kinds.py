"""The action models and the code that carries the actions out name the same actions: each modelled action has
a behaviour and a colour on the display, and nothing else has one."""

from systems.action_display import ACTION_COLORS
from systems.action_kinds import action_kinds
from systems.behaviours import BEHAVIOURS


def test_the_behaviours_carry_out_the_modelled_actions_and_no_other():
    assert sorted(BEHAVIOURS) == sorted(action_kinds("tube").names)


def test_the_display_has_a_colour_for_each_modelled_action_and_no_other():
    assert sorted(ACTION_COLORS) == sorted(action_kinds("tube").names)


def test_the_gripper_keeps_the_tool_while_it_is_placed_pulled_and_moved_away():
    kinds = action_kinds("tube")
    assert kinds.names == ("find_tool", "grip_tool", "position_tool", "pull_cube", "move_tool_away", "ungrip_tool")
    assert kinds.holding == {"position_tool", "pull_cube", "move_tool_away"}
