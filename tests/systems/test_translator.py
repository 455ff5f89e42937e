"""The translator: literals from records built here, the solver's primitive goal, the Drake system.

Geometry (metres, W): the tube's outer box is x 0.60..0.90, y -0.12..0.02 and its free floor
x 0.60..0.89, y -0.11..0.01. The cube (0.05 side) sits 0.08 behind the mouth (x 0.68..0.73) against
the left (y -0.04..0.01) or the right wall (y -0.11..-0.06). The tools lie on the table: handles
0.30 x 0.02 along x, hooks 0.05-0.06 long across and 0.02-0.03 wide.
"""

import math
from dataclasses import replace

import pytest

from systems.messages import (
    ActiveAction,
    Box2,
    DetectedObject,
    Pose2,
    PrimitiveGoal,
    PrimitiveStateError,
    PrimitiveStates,
    Term,
    bounding_box,
    box_corners,
)
from systems.prolog_engine import PrologError, Var
from systems.translator import Translator, abstract_state_of, primitive_goal_of

from support.records import (
    CUBE_DEEP,
    CUBE_OUT,
    CUBE_RIGHT,
    HOOK_LEFT_BACK,
    HOOK_RIGHT_BACK,
    HYPOTHESIS,
    POSITION,
    lit,
    moved_rigidly,
    record,
    tool,
)

# --- abstract_state_of ----------------------------------------------------------------------------

def test_state_is_a_sorted_tuple_of_ground_literals():
    state = abstract_state_of("tube", record())
    assert isinstance(state, tuple)
    assert list(state) == sorted(state, key=lambda t: (t.name, t.args))
    assert all(isinstance(t, Term) and all(isinstance(a, str) for a in t.args) for t in state)
    assert len(set(state)) == len(state)


def test_cube_in_the_tube_on_the_left():
    state = abstract_state_of("tube", record())
    for expected in (lit("in_tube", "cube", "tube"), lit("in_tube_side", "cube", "tube", "left"),
                     lit("in_tube_depth", "cube", "tube", "shallow"), lit("gripper_empty"),
                     lit("cube", "cube"), lit("tube", "tube")):
        assert expected in state
    assert lit("out_of_tube", "cube", "tube") not in state


def test_cube_on_the_right_and_deep():
    assert lit("in_tube_side", "cube", "tube", "right") in abstract_state_of("tube", record(cube=CUBE_RIGHT))
    assert lit("in_tube_depth", "cube", "tube", "deep") in abstract_state_of("tube", record(cube=CUBE_DEEP))


def test_cube_out_of_the_tube():
    state = abstract_state_of("tube", record(cube=CUBE_OUT))
    assert lit("out_of_tube", "cube", "tube") in state
    assert not [t for t in state if t.name in ("in_tube", "in_tube_side", "in_tube_depth")]


def test_tool_set_structure():
    state = abstract_state_of("tube", record())
    structure = {t for t in state if t.name in ("attached_end", "attached_side")}
    assert structure == {
        lit("attached_end", "tool_1_grasp_1", "tool_1_hook_1", "back"),
        lit("attached_side", "tool_1_grasp_1", "tool_1_hook_1", "left"),
        lit("attached_end", "tool_2_grasp_1", "tool_2_hook_1", "back"),
        lit("attached_side", "tool_2_grasp_1", "tool_2_hook_1", "right"),
        lit("attached_end", "tool_3_grasp_1", "tool_3_hook_1", "back"),
        lit("attached_side", "tool_3_grasp_1", "tool_3_hook_1", "left"),
        lit("attached_end", "tool_3_grasp_1", "tool_3_hook_2", "back"),
        lit("attached_side", "tool_3_grasp_1", "tool_3_hook_2", "right"),
        lit("attached_end", "tool_5_grasp_1", "tool_5_hook_1", "front"),
        lit("attached_side", "tool_5_grasp_1", "tool_5_hook_1", "left"),
    } | {  # held at the other end, each hook is at the other end and on the other side
        lit(name, f"tool_{h[5]}_grasp_2", h, {"back": "front", "front": "back", "left": "right", "right": "left"}[v])
        for name, h, v in [("attached_end", "tool_1_hook_1", "back"), ("attached_side", "tool_1_hook_1", "left"),
                           ("attached_end", "tool_2_hook_1", "back"), ("attached_side", "tool_2_hook_1", "right"),
                           ("attached_end", "tool_3_hook_1", "back"), ("attached_side", "tool_3_hook_1", "left"),
                           ("attached_end", "tool_3_hook_2", "back"), ("attached_side", "tool_3_hook_2", "right"),
                           ("attached_end", "tool_5_hook_1", "front"), ("attached_side", "tool_5_hook_1", "left")]}
    assert lit("handle", "tool_4", "tool_4_grasp_1") in state
    assert not [t for t in state if t.name == "hook" and t.args[0] == "tool_4"]
    assert lit("part_of", "tool_3_hook_2", "tool_3") in state


def test_sizes():
    state = abstract_state_of("tube", record())
    assert lit("wider", "tool_1_hook_1", "tool_1_grasp_1") in state       # 0.03 against 0.02
    assert lit("narrower", "tool_1_grasp_1", "tube") in state
    assert lit("longer", "tool_1_grasp_1", "tube") in state               # 0.30 against 0.29
    assert lit("fits_across", "tool_1_hook_1", "tube") in state
    assert lit("narrower", "tool_2_hook_1", "tool_2_grasp_1") not in state  # both 0.02


def test_gripping_comes_from_held_tool():
    state = abstract_state_of("tube", record(held="tool_2"))
    assert lit("gripping", "tool_2", "tool_2_grasp_1") in state
    assert lit("gripping", "tool_2", "tool_2_grasp_2") in abstract_state_of("tube", record(held="tool_2", grasp=2))
    assert lit("gripper_empty") not in state


def test_positioned_tool_touches_the_cube_back():
    positioned = tool("tool_1", **HOOK_LEFT_BACK, dx=0.04, dy=0.2375)
    state = abstract_state_of("tube", record(tools=(positioned,), held="tool_1"))
    assert lit("touching", "tool_1_hook_1", "cube", "back") in state
    assert lit("in_free_space", "tool_1_grasp_1", "tube") in state
    assert lit("away_from", "tool_1", "cube") not in state


def test_invalid_record_gives_the_empty_state():
    assert abstract_state_of("tube", PrimitiveStates(valid=False, reason="too dark")) == ()


def test_non_record_is_refused_by_name():
    with pytest.raises(TypeError, match="PrimitiveStates record, got dict"):
        abstract_state_of("tube", {"objects": []})


def test_malformed_record_cannot_be_built():
    with pytest.raises(PrimitiveStateError, match="held_tool 'tool_9'"):
        record(held="tool_9")
    with pytest.raises(PrimitiveStateError, match="handle of tool tool_1"):
        DetectedObject("tool", "tool_1", Pose2(0.55, -0.25), Box2(-0.15, -0.05, 0.15, 0.05))


def test_unknown_shapes_have_no_literals():
    blob = DetectedObject("unknown", "unknown_1", Pose2(0.3, 0.2, 0.4), Box2(-0.05, -0.02, 0.05, 0.02))
    with_blob = PrimitiveStates(time=1.0, objects=record().objects + (blob,))
    assert abstract_state_of("tube", with_blob) == abstract_state_of("tube", record())


def test_a_handle_wider_than_the_gripper_opens_is_not_graspable():
    wide = tool("tool_2", handle=(0.42, -0.44, 0.72, -0.40))           # 0.04 across: the fingertips open 0.0387
    state = abstract_state_of("tube", record(tools=(tool("tool_1", **HOOK_LEFT_BACK), wide)))
    assert lit("graspable", "tool_1") in state
    assert lit("graspable", "tool_2") not in state
    assert lit("tool", "tool_2") in state                                 # a valid world: it is there, unusable
    assert lit("graspable", "tool_1") not in abstract_state_of("tube", record(), gripper=(0.02, 0.003))


# The whole scene moved rigidly: turned by each yaw about some point, the tube's axis with it.
SCENE_MOTIONS = [Pose2(0.0, 0.0, math.radians(d)) for d in (0, 30, -45, 90, 180)] + [Pose2(0.31, -0.2, 0.7)]


@pytest.mark.parametrize("X_WS", SCENE_MOTIONS)
def test_relations_are_the_tube_s_at_every_yaw(X_WS):
    positioned = tool("tool_1", **HOOK_LEFT_BACK, dx=0.04, dy=0.2375)
    for scene in (record(), record(cube=CUBE_RIGHT, held="tool_2"), record(cube=CUBE_DEEP),
                  record(cube=CUBE_OUT), record(tools=(positioned,), held="tool_1")):
        assert abstract_state_of("tube", moved_rigidly(scene, X_WS)) == abstract_state_of("tube", scene)


def test_a_rotated_tool_keeps_its_hook_end_and_side():
    for degrees in (0, 30, 90, -135, 180):
        turned = replace(tool("tool_1", **HOOK_LEFT_BACK), pose=Pose2(0.3, -0.4, math.radians(degrees)))
        state = abstract_state_of("tube", record(tools=(turned,)))
        assert lit("attached_end", "tool_1_grasp_1", "tool_1_hook_1", "back") in state
        assert lit("attached_side", "tool_1_grasp_1", "tool_1_hook_1", "left") in state


# --- primitive_goal_of -------------------------------------------------------------------------

def test_goal_for_the_cube_on_the_left():
    goal = primitive_goal_of("tube", record(tools=(tool("tool_1", **HOOK_LEFT_BACK),), held="tool_1"), POSITION)
    assert goal.solved and goal.step == 3 and goal.dropped == ()
    assert goal.action == lit("position_tool", "tool_1", "tool_1_hook_1", "cube", "tube")
    # The handle's centre (0.57, -0.31) moves by (0.04, 0.2375): its back end to x 0.76, its left side to -0.0625.
    assert goal.tool_pose.x - 0.57 == pytest.approx(0.04) and goal.tool_pose.y + 0.31 == pytest.approx(0.2375)
    target_handle = bounding_box(goal.tool_pose.apply(box_corners(goal.handle)))
    assert target_handle.x_max == pytest.approx(0.76)
    assert target_handle.y_max == pytest.approx(-0.0625)


def test_goal_for_the_cube_on_the_right():
    action = ActiveAction(name="position_tool", args=("tool_2", "tool_2_hook_1", "cube", "tube"), step=7,
                          plan_status="running", hypothesis=HYPOTHESIS)
    goal = primitive_goal_of("tube", record(cube=CUBE_RIGHT, tools=(tool("tool_2", **HOOK_RIGHT_BACK),), held="tool_2"),
                             action)
    assert goal.solved and goal.step == 7
    # The handle's centre is at (0.57, -0.41).
    assert goal.tool_pose.x - 0.57 == pytest.approx(0.04) and goal.tool_pose.y + 0.41 == pytest.approx(0.3825)


def test_reaching_the_goal_makes_the_tool_pose_hold():
    goal = primitive_goal_of("tube", record(tools=(tool("tool_1", **HOOK_LEFT_BACK),), held="tool_1"), POSITION)
    moved = tool("tool_1", **HOOK_LEFT_BACK, dx=goal.tool_pose.x - 0.57, dy=goal.tool_pose.y + 0.31)
    assert lit("touching", "tool_1_hook_1", "cube", "back") in abstract_state_of("tube", record(tools=(moved,),
                                                                                        held="tool_1"))


def test_unreachable_constraint_is_dropped_and_reported():
    goal = primitive_goal_of("tube", record(cube=CUBE_DEEP, tools=(tool("tool_1", **HOOK_LEFT_BACK),), held="tool_1"),
                             POSITION)
    assert goal.solved
    assert goal.dropped == (lit("touching", "tool_1_hook_1", "cube", "back"),)


def test_no_pose_when_the_tool_is_not_held():
    goal = primitive_goal_of("tube", record(), POSITION)
    assert not goal.solved and goal.reason == "preconditions_false"


def test_no_goal_for_other_actions():
    pull = ActiveAction(name="pull_cube", args=("tool_1", "tool_1_hook_1", "cube", "tube"), plan_status="running")
    assert primitive_goal_of("tube", record(held="tool_1"), pull) == PrimitiveGoal()


@pytest.mark.parametrize("degrees", [30, -45, 90])
def test_goal_in_a_turned_tube_puts_the_hook_on_the_cube_s_back_face(degrees):
    X_WS = Pose2(0.2, -0.1, math.radians(degrees))
    held = tool("tool_1", **HOOK_LEFT_BACK)
    scene = moved_rigidly(record(tools=(held,), held="tool_1"), X_WS)
    tube = scene.by_id("tube")
    goal = primitive_goal_of("tube", scene, POSITION)
    assert goal.solved and goal.dropped == ()
    assert goal.tool_pose.yaw == pytest.approx(tube.pose.yaw)          # the handle along the tube's axis
    # The same place in the tube's frame as with the tube square to W: T 0.01 behind the mouth, 0.0225 right.
    X_UT = tube.pose.inverse().compose(goal.tool_pose)
    assert (X_UT.x, X_UT.y, X_UT.yaw) == pytest.approx((0.01, -0.0225, 0.0), abs=1e-9)
    placed = replace(scene, objects=tuple(replace(o, pose=goal.tool_pose) if o.id == "tool_1" else o
                                          for o in scene.objects))
    state = abstract_state_of("tube", placed)
    assert lit("touching", "tool_1_hook_1", "cube", "back") in state
    assert lit("in_free_space", "tool_1_grasp_1", "tube") in state


def test_the_goal_uses_the_hypothesis_the_action_carries():
    scene = record(tools=(tool("tool_1", **HOOK_LEFT_BACK),), held="tool_1")
    front = [Term("tool_pose", (Var("H"), Var("K"), Var("C"), Var("T"))),
             Term("attached_end", (Var("H"), Var("K"), "back")), Term("touching", (Var("K"), Var("C"), "front"))]
    at_front = primitive_goal_of("tube", scene, replace(POSITION, hypothesis=front))
    at_back = primitive_goal_of("tube", scene, POSITION)
    # The hook's back face (T x 0.15) on the cube's front face (x 0.68), or its front face (0.12) on the back (0.73).
    assert at_front.tool_pose.x == pytest.approx(0.68 - 0.15)
    assert at_back.tool_pose.x == pytest.approx(0.73 - 0.12)


def test_no_goal_without_a_hypothesis():
    goal = primitive_goal_of("tube", record(tools=(tool("tool_1", **HOOK_LEFT_BACK),), held="tool_1"),
                             replace(POSITION, hypothesis=None))
    assert not goal.solved and goal.reason == "the action carries no tool_pose hypothesis"


def test_unknown_object_in_the_action_is_named():
    action = ActiveAction(name="position_tool", args=("tool_9", "tool_1_hook_1", "cube", "tube"),
                          plan_status="running", hypothesis=HYPOTHESIS)
    with pytest.raises(PrologError, match="tool_9"):
        primitive_goal_of("tube", record(held="tool_1"), action)


# --- the Drake system -----------------------------------------------------------------------

def test_translator_system_outputs():
    translator = Translator("tube")
    context = translator.CreateDefaultContext()
    translator.get_input_port(0).FixValue(context, record(tools=(tool("tool_1", **HOOK_LEFT_BACK),), held="tool_1"))
    translator.GetInputPort("active_action").FixValue(context, POSITION)
    state = translator.GetOutputPort("abstract_state").Eval(context)
    assert lit("gripping", "tool_1", "tool_1_grasp_1") in state
    goal = translator.GetOutputPort("primitive_goal").Eval(context)
    assert goal.solved and goal.tool_pose.x - 0.57 == pytest.approx(0.04)  # the handle's centre moves by 0.04


def test_translator_on_an_empty_record():
    translator = Translator("tube")
    context = translator.CreateDefaultContext()
    translator.get_input_port(0).FixValue(context, PrimitiveStates())
    translator.get_input_port(1).FixValue(context, ActiveAction())
    assert translator.GetOutputPort("abstract_state").Eval(context) == (lit("gripper_empty"),)
    assert translator.GetOutputPort("primitive_goal").Eval(context) == PrimitiveGoal()


def test_translator_refuses_a_non_record_on_its_port():
    translator = Translator("tube")
    context = translator.CreateDefaultContext()
    translator.get_input_port(0).FixValue(context, "cube in tube")
    with pytest.raises(TypeError, match="PrimitiveStates record, got str"):
        translator.GetOutputPort("abstract_state").Eval(context)


def test_translator_refuses_a_non_action_on_its_port():
    translator = Translator("tube")
    context = translator.CreateDefaultContext()
    translator.get_input_port(0).FixValue(context, record(held="tool_1"))
    translator.GetInputPort("active_action").FixValue(context, ("position_tool", "tool_1"))
    with pytest.raises(TypeError, match="ActiveAction, got tuple"):
        translator.GetOutputPort("primitive_goal").Eval(context)
