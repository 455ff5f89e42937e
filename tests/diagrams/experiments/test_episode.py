"""Whole episodes of the tool-use diagram, judged by physics. Each episode is ~15 s simulated."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform

from diagrams.experiments.episode import ActionRecord, EpisodeRun, Outcome
from diagrams.experiments.randomize import with_cube
from diagrams.experiments.teacher import tool_chooser
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.messages import PrimitiveStates, Term
from systems.perception import detect_objects, world_record
from systems.prolog_engine import Var

from support.stations import default_scenario

HANDLE, HOOK, CUBE, TUBE = Var("Handle"), Var("Hook"), Var("Cube"), Var("Tube")
# Without the side condition, so that a hook on the wrong side is tried, not refused by the planner.
NO_SIDE_CONDITION = [Term("tool_pose", (HANDLE, HOOK, CUBE, TUBE)), Term("attached_end", (HANDLE, HOOK, "back")),
                     Term("touching", (HOOK, CUBE, "back"))]


def episode(side: str, tool: str, hypothesis=None, time_limit: float = 40.0, prepare=None):
    scenario = with_cube(default_scenario(), side, 0.08)
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, tool), hypothesis=hypothesis)
    if prepare is not None:
        prepare(scenario, run)
    return run, run.run(time_limit=time_limit)


def final_state(run) -> bytes:
    station = run.diagram.GetSubsystemByName("station")
    return station.GetOutputPort("plant.state").Eval(station.GetMyContextFromRoot(run.context)).tobytes()


@pytest.fixture(scope="module")
def teacher_left():
    return [episode("left", "tool_a") for _ in range(2)]


def test_teacher_demonstration_succeeds_with_the_cube_on_the_left(teacher_left):
    _, outcome = teacher_left[0]
    assert outcome.result == "success", outcome.reason
    assert outcome.plan_status == "complete"
    assert [a.name for a in outcome.actions] == ["find_tool", "grip_tool", "position_tool", "pull_cube",
                                                 "move_tool_away", "ungrip_tool"]
    assert outcome.cube_end[0] < outcome.cube_start[0] - 0.1 and outcome.fixture_moved < 0.02
    assert "in_tube_side(cube, tube, left)" in outcome.abstract_state_before_pull
    assert outcome.pose["solved"] and not outcome.pose["dropped"]


def test_the_same_scenario_and_seed_give_the_same_outcome_and_final_state(teacher_left):
    (run_a, a), (run_b, b) = teacher_left
    ignore_wall = {"wall_s"}
    assert {k: v for k, v in a.to_json().items() if k not in ignore_wall} == \
        {k: v for k, v in b.to_json().items() if k not in ignore_wall}
    assert final_state(run_a) == final_state(run_b)


def test_teacher_demonstration_succeeds_with_the_cube_on_the_right():
    _, outcome = episode("right", "tool_b")  # hook on the right at the back
    assert outcome.result == "success", outcome.reason
    assert "in_tube_side(cube, tube, right)" in outcome.abstract_state_before_pull


def test_a_hook_on_the_wrong_side_fails_and_the_cube_stays_in_the_tube():
    _, outcome = episode("left", "tool_b", hypothesis=NO_SIDE_CONDITION)
    assert outcome.plan_status == "complete"  # every action was carried out...
    assert outcome.result == "failure"  # ...and physics says no
    assert outcome.cube_end[0] > 0.60 + 0.025  # the cube's centre is still inside the mouth


def test_the_straight_stick_cannot_be_placed_and_the_cube_stays_in_the_tube():
    _, outcome = episode("left", "tool_d")
    assert outcome.result == "error" and outcome.plan_status == "no_plan"
    assert "no_tool_satisfies" in outcome.reason  # it has no hook for the tool pose to place
    assert np.allclose(outcome.cube_end, outcome.cube_start, atol=1e-3)


BUMP = np.array([0.022, -0.021, 0.0])  # 3.04 cm in the table plane


def test_visual_servoing_takes_a_tool_3cm_from_where_the_global_camera_saw_it():
    assert np.linalg.norm(BUMP) >= 0.03
    def bump_tool_after_the_first_look(scenario, run):
        run.simulator.AdvanceTo(0.05)  # the global camera has looked (t = 0); its next look is at 0.5 s
        plant = run.diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
        context = plant.GetMyMutableContextFromRoot(run.context)
        body = plant.GetBodyByName("tool_a")
        X = body.EvalPoseInWorld(context)
        plant.SetFreeBodyPose(context, body, RigidTransform(X.rotation(), X.translation() + BUMP))

    scenario = default_scenario()
    scenario.global_camera.fps = 0.05  # one look in the whole episode: it never sees the bump
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, "tool_a"))
    bump_tool_after_the_first_look(scenario, run)
    outcome = run.run(time_limit=40.0)
    assert [a.name for a in outcome.actions][:3] == ["find_tool", "grip_tool", "position_tool"], outcome.reason
    assert outcome.result == "success", outcome.reason


def test_an_unreachable_goal_is_an_error_outcome():
    scenario = default_scenario(table=type(default_scenario().table)(top_z=-0.62))
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, "tool_a"))
    outcome = run.run(time_limit=60.0)
    assert outcome.result == "error"
    assert "inverse kinematics" in outcome.reason


def test_meshcat_shows_the_active_action_and_the_planned_tool_pose():
    from pydrake.geometry import Meshcat, MeshcatParams

    from systems.action_display import PLANNED_POSE, SIGNS

    meshcat = Meshcat(MeshcatParams(host="localhost"))
    scenario = default_scenario()
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, "tool_a"), meshcat=meshcat)
    run.simulator.AdvanceTo(0.3)
    assert meshcat.HasPath(f"{SIGNS}/find_tool") and meshcat.HasPath(PLANNED_POSE)


def test_the_first_image_is_what_the_first_look_saw():
    """The image the learner's report shows beside a choice: detected again, it gives the record the choice was
    made from, tool by tool (the wrist camera, which also looked at t = 0, sees no tool whole from home)."""
    scenario = default_scenario()
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, "tool_a"))
    run.run(time_limit=0.1)
    knowledge = scene_knowledge(scenario)
    view = detect_objects(run.first_image, camera_model(scenario.global_camera),
                          global_camera_pose(scenario.global_camera), knowledge)
    again = world_record(PrimitiveStates(valid=False, reason="nothing seen yet"), view, 0.0)
    looked = run.first_look[0]
    assert [(o.id, o.pose, o.extent, o.hooks) for o in again.of_kind("tool")] == \
        [(o.id, o.pose, o.extent, o.hooks) for o in looked.of_kind("tool")]
    assert len(looked.of_kind("tool")) == len(scenario.tools)


def test_the_outcome_is_the_placed_hooks_whatever_hook_was_asked_for():
    actions = [ActionRecord("find_tool", ["tool_3"], 0.1, 2.0), ActionRecord("grip_tool", ["tool_3"], 2.0, 2.5),
               ActionRecord("position_tool", ["tool_3", "tool_3_hook_2", "cube", "tube"], 2.5, 5.0)]
    outcome = Outcome("failure", "", "tool_3", "complete", "", actions, [], None, [], [], 0.0, 6.0, 1.0)
    assert outcome.placed_hook == "tool_3_hook_2"
    assert dataclasses.replace(outcome, actions=actions[:2]).placed_hook is None  # no tool was placed


class DivergingSimulator:
    """The episode's simulator, whose physics diverges once the episode is under way (as SceneGraph reports a
    non-finite pose)."""

    def __init__(self, simulator):
        self._simulator = simulator

    def __getattr__(self, name):
        return getattr(self._simulator, name)

    def AdvanceTo(self, t):
        if t > 0.5:
            raise RuntimeError("SceneGraph encountered a non-finite value (e.g., NaN or infinity) on a pose input "
                               "port.\nmore lines")
        return self._simulator.AdvanceTo(t)


def test_a_simulation_that_diverges_is_an_error_outcome_not_an_exception():
    scenario = default_scenario()
    run = EpisodeRun(scenario, tool_chooser(scenario, None))
    run.simulator = DivergingSimulator(run.simulator)
    outcome = run.run(time_limit=5.0)
    assert outcome.result == "error"
    assert outcome.reason.startswith("the simulation failed at ") and outcome.reason.endswith("on a pose input port.")
    run.close()
