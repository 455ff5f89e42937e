"""The planner system: the action sequence as the abstract state changes and the controllers report."""

import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from systems.messages import ActiveAction, ControllerStatus, Term
from systems.planner import (
    PlanProgress,
    PlanResult,
    PrologPlanner,
    make_plan,
    next_progress,
    restricted_to_choice,
)
from systems.prolog_engine import PrologError, Var
from systems.translator import Translator, abstract_state_of

from support.records import (
    CUBE_LEFT,
    CUBE_OUT,
    CUBE_RIGHT,
    HOOK_LEFT_BACK,
    HOOK_LEFT_FRONT,
    HOOK_RIGHT_BACK,
    HYPOTHESIS,
    STICK,
    T_BACK,
    record,
    tool,
)

PERIOD = 0.05
TABLE_1 = ("find_tool(tool_1, tool_1_grasp_1)", "grip_tool(tool_1, tool_1_grasp_1)",
           "position_tool(tool_1, tool_1_hook_1, cube, tube)",
           "pull_cube(tool_1, tool_1_hook_1, cube, tube)", "move_tool_away(tool_1, cube)", "ungrip_tool(tool_1)")


def lit(name, *args):
    return Term(name, args)


class Harness:
    """A PrologPlanner in its own context and simulator, its inputs fixed by the test."""

    def __init__(self, **options):
        self.planner = PrologPlanner("tube", period=PERIOD, **options)
        self.context = self.planner.CreateDefaultContext()
        self.simulator = Simulator(self.planner, self.context)
        self.observe(())
        self.report("idle")

    def observe(self, abstract_state):
        self.planner.GetInputPort("abstract_state").FixValue(self.context, abstract_state)

    def report(self, state, active=None, message=""):
        status = ControllerStatus(state, active.step, active.name, message) if active else ControllerStatus(state)
        self.planner.GetInputPort("controller_status").FixValue(self.context, status)

    def active(self) -> ActiveAction:
        return self.planner.GetOutputPort("active_action").Eval(self.context)

    def tick(self) -> ActiveAction:
        self.simulator.AdvanceTo(self.context.get_time() + PERIOD)
        return self.active()


# The scene as the translator sees it at each stage of Table 1 (tool_1 hooks left at the back; tool_2
# is a straight stick).
def seen(cube=CUBE_LEFT, dx=0.0, dy=0.0, held="tool_1"):
    tools = (tool("tool_1", **HOOK_LEFT_BACK, dx=dx, dy=dy), tool("tool_2", **STICK))
    return abstract_state_of("tube", record(cube=cube, tools=tools, held=held))


ON_TABLE = seen(held=None)
GRIPPED = seen()
POSITIONED = seen(dx=0.04, dy=0.2375)
PULLED = seen(cube=CUBE_OUT, dx=-0.14, dy=0.2375)          # the hook still on the cube's back face
MOVED_AWAY = seen(cube=CUBE_OUT, dx=-0.14, dy=0.10)
RELEASED = seen(cube=CUBE_OUT, dx=-0.14, dy=0.10, held=None)


def test_waits_for_objects_before_planning():
    harness = Harness()
    assert harness.active().plan_status == "waiting"
    assert harness.tick().plan_status == "waiting"
    harness.observe((lit("gripper_empty"),))                   # a record with nothing in it
    assert harness.tick().plan_status == "waiting"


def test_plans_table_1():
    harness = Harness()
    harness.observe(ON_TABLE)
    active = harness.tick()
    assert tuple(str(a) for a in active.plan) == TABLE_1
    assert (active.name, active.args, active.index, active.step, active.plan_status) == (
        "find_tool", ("tool_1", "tool_1_grasp_1"), 0, 1, "running")


def test_stage_states_are_what_the_effects_need():
    assert lit("touching", "tool_1_hook_1", "cube", "back") in POSITIONED
    assert {lit("out_of_tube", "cube", "tube"), lit("touching", "tool_1_hook_1", "cube", "back")} <= set(PULLED)
    assert {lit("away_from", "tool_1", "cube"), lit("gripping", "tool_1", "tool_1_grasp_1")} <= set(MOVED_AWAY)
    assert lit("gripper_empty") in RELEASED


def test_advances_on_add_effects_and_on_controller_done():
    harness = Harness()
    harness.observe(ON_TABLE)
    find = harness.tick()
    assert harness.tick() == find                              # above_tool is not perceived: it waits
    harness.report("done", find)                               # ... for the controller
    grip = harness.tick()
    assert (grip.name, grip.index, grip.step) == ("grip_tool", 1, 2)
    names = []
    for observed in (GRIPPED, POSITIONED, PULLED, MOVED_AWAY, RELEASED):  # each action's add effects
        harness.observe(observed)
        names.append(harness.tick().name)
    assert names == ["position_tool", "pull_cube", "move_tool_away", "ungrip_tool", ""]
    final = harness.active()
    assert final.plan_status == "complete" and final.index == 6
    assert harness.tick() == final


def test_observed_effects_wait_while_the_controller_still_runs_the_action():
    harness = Harness()
    harness.observe(GRIPPED)
    position = harness.tick()
    assert position.name == "position_tool"
    harness.report("running", position)
    harness.observe(POSITIONED)                                # over the target, not yet lowered into it
    assert harness.tick() == position
    harness.report("done", position)
    assert harness.tick().name == "pull_cube"


def test_done_for_another_step_is_ignored():
    harness = Harness()
    harness.observe(ON_TABLE)
    find = harness.tick()
    harness.report("done", ActiveAction(name="find_tool", args=("tool_1", "tool_1_grasp_1"), step=find.step + 5))
    assert harness.tick() == find


def test_replans_when_an_action_fails():
    harness = Harness()
    harness.observe(GRIPPED)                                   # already holding tool_1
    position = harness.tick()
    assert position.name == "position_tool" and position.step == 1
    harness.report("failed", position, "IK found no solution")
    replanned = harness.tick()
    assert replanned.name == "position_tool" and replanned.step == 2 and replanned.index == 0
    assert replanned.reason == "position_tool(tool_1, tool_1_hook_1, cube, tube) failed: IK found no solution"
    assert harness.tick() == replanned                         # the old step's failure is not counted twice


def test_gives_up_after_max_replans():
    harness = Harness(max_replans=2)
    harness.observe(GRIPPED)
    active = harness.tick()
    for _ in range(2):
        harness.report("failed", active)
        active = harness.tick()
        assert active.plan_status == "running"
    harness.report("failed", active, "collision")
    failed = harness.tick()
    assert failed.plan_status == "failed" and failed.name == ""
    assert failed.reason.endswith("failed: collision; gave up after 2 replans")


def test_no_plan_without_a_tool_with_reason():
    harness = Harness()
    harness.observe(abstract_state_of("tube", record(tools=())))
    active = harness.tick()
    assert (active.plan_status, active.reason, active.name) == ("no_plan", "no_tool", "")


def test_no_plan_when_no_tool_satisfies_the_tool_pose():
    harness = Harness()
    harness.observe(abstract_state_of("tube", record(tools=(tool("tool_2", **STICK),))))
    assert harness.tick().reason == "no_tool_satisfies(tool_pose)"


def test_goal_naming_an_unknown_object_is_an_error():
    harness = Harness(goal=Term("out_of_tube", ("cube_9", "tube")))
    harness.observe(ON_TABLE)
    with pytest.raises(PrologError, match="cube_9"):
        harness.tick()


def test_wrong_values_on_the_ports_are_refused():
    harness = Harness()
    harness.observe(["in_tube(cube, tube)"])
    with pytest.raises(TypeError, match="abstract_state must be a tuple of Term"):
        harness.tick()
    harness = Harness()
    harness.planner.GetInputPort("controller_status").FixValue(harness.context, "done")
    with pytest.raises(TypeError, match="controller_status must be a ControllerStatus"):
        harness.tick()


def test_controller_status_is_checked():
    with pytest.raises(ValueError, match="state must be one of"):
        ControllerStatus("finished")


def test_active_action_has_no_direct_feedthrough():
    planner = PrologPlanner("tube")
    assert not planner.HasDirectFeedthrough(0, 0) and not planner.HasDirectFeedthrough(1, 0)


def abstract_layer_diagram(hypothesis=None):
    """A Translator and a PrologPlanner in one Diagram, closing the loop; the record and the controller's status
    are inputs, the primitive goal the output."""
    builder = DiagramBuilder()
    translator = builder.AddSystem(Translator("tube"))
    planner = builder.AddSystem(PrologPlanner("tube", period=PERIOD, hypothesis=hypothesis))
    builder.Connect(translator.GetOutputPort("abstract_state"), planner.GetInputPort("abstract_state"))
    builder.Connect(planner.GetOutputPort("active_action"), translator.GetInputPort("active_action"))
    builder.ExportInput(translator.GetInputPort("primitive_states"), "primitive_states")
    builder.ExportInput(planner.GetInputPort("controller_status"), "controller_status")
    builder.ExportOutput(translator.GetOutputPort("primitive_goal"), "primitive_goal")
    return builder.Build()


def primitive_goal_after_a_look(diagram):
    context = diagram.CreateDefaultContext()
    diagram.GetInputPort("primitive_states").FixValue(context, record(tools=(tool("tool_1", **HOOK_LEFT_BACK),),
                                                                      held="tool_1"))
    diagram.GetInputPort("controller_status").FixValue(context, ControllerStatus())
    Simulator(diagram, context).AdvanceTo(PERIOD)
    return diagram.GetOutputPort("primitive_goal").Eval(context)


def test_translator_and_planner_close_the_loop_without_an_algebraic_loop():
    goal = primitive_goal_after_a_look(abstract_layer_diagram())
    assert goal.solved and goal.action == lit("position_tool", "tool_1", "tool_1_hook_1", "cube", "tube")


def test_two_diagrams_in_one_process_plan_and_place_with_their_own_hypotheses():
    H, K, C = Var("H"), Var("K"), Var("C")
    front = [Term("tool_pose", (H, K, C, Var("T"))), Term("attached_end", (H, K, "back")),
             Term("touching", (K, C, "front"))]
    at_back, at_front = abstract_layer_diagram(), abstract_layer_diagram(front)   # both built before either runs
    back_goal, front_goal = primitive_goal_after_a_look(at_back), primitive_goal_after_a_look(at_front)
    # The hook's front face (T x 0.12) on the cube's back face (W x 0.73), or its back face (0.15) on the front (0.68).
    assert back_goal.solved and back_goal.tool_pose.x == pytest.approx(0.73 - 0.12)
    assert front_goal.solved and front_goal.tool_pose.x == pytest.approx(0.68 - 0.15)
    assert primitive_goal_after_a_look(at_back).tool_pose == back_goal.tool_pose


def test_next_progress_without_a_simulator():
    plan = make_plan("tube", GRIPPED, Term("out_of_tube", ("cube", "tube")), HYPOTHESIS)
    assert plan.found and len(plan.plan) == 4
    running = next_progress(PlanProgress(), GRIPPED, ControllerStatus(), lambda s: plan, max_replans=1)
    assert (running.status, running.index, running.step) == ("running", 0, 1)
    assert next_progress(running, POSITIONED, ControllerStatus(), lambda s: PlanResult(False), 1).index == 1


def test_make_plan_reports_the_reason():
    assert make_plan("tube", abstract_state_of("tube", record(tools=())), Term("out_of_tube", ("cube", "tube")),
                     HYPOTHESIS) == PlanResult(found=False, reason="no_tool", hypothesis=HYPOTHESIS)


def test_a_tool_too_wide_to_grip_is_never_planned_with():
    wide = tool("tool_1", handle=(0.42, -0.34, 0.72, -0.30), hooks=HOOK_LEFT_BACK["hooks"])  # 0.04 across
    result = make_plan("tube", abstract_state_of("tube", record(tools=(wide,))), Term("out_of_tube", ("cube", "tube")),
                       HYPOTHESIS)
    assert result == PlanResult(found=False, reason="not_graspable([tool_1])", hypothesis=HYPOTHESIS)


# --- the hypothesis and the choice: arguments, never global ---------------------------------------

def right_side_hypothesis():
    """A clause that wants the hook on the right, whatever side the cube is on."""
    H, K, C = Var("H"), Var("K"), Var("C")
    return [Term("tool_pose", (H, K, C, Var("T"))), Term("attached_side", (H, K, "right")),
            Term("touching", (K, C, "back"))]


def test_two_planners_in_one_process_each_plan_with_their_own_hypothesis():
    both = (tool("tool_1", **HOOK_LEFT_BACK), tool("tool_2", **HOOK_RIGHT_BACK))
    observed = abstract_state_of("tube", record(tools=both))
    default, right = Harness(), Harness(hypothesis=right_side_hypothesis())
    for harness in (default, right, default):                 # built and stepped in turn, in one process
        harness.observe(observed)
    assert default.tick().args == ("tool_1", "tool_1_grasp_1")
    assert right.tick().args == ("tool_1", "tool_1_grasp_2")     # its left hook, held by its other end
    assert default.tick().args == ("tool_1", "tool_1_grasp_1")
    assert right.active().hypothesis == right_side_hypothesis()
    assert default.active().hypothesis == HYPOTHESIS


def test_the_choice_set_in_a_context_holds_the_planner_to_it():
    both = (tool("tool_1", **HOOK_LEFT_BACK), tool("tool_2", **HOOK_RIGHT_BACK))
    harness = Harness()
    harness.planner.set_choice(harness.context, "tool_2", None, right_side_hypothesis())
    harness.observe(abstract_state_of("tube", record(tools=both)))
    active = harness.tick()
    assert active.args == ("tool_2", "tool_2_grasp_1") and active.hypothesis == right_side_hypothesis()
    other = Harness()                                          # another context keeps the default
    other.observe(abstract_state_of("tube", record(tools=both)))
    assert other.tick().args == ("tool_1", "tool_1_grasp_1")


def test_a_chosen_tool_without_a_hypothesis_keeps_the_planner_s_own():
    harness = Harness(hypothesis=right_side_hypothesis())
    harness.planner.set_choice(harness.context, "tool_2")
    harness.observe(abstract_state_of("tube", record(tools=(tool("tool_2", **HOOK_RIGHT_BACK),))))
    assert harness.tick().hypothesis == right_side_hypothesis()


def test_a_hook_needs_its_tool():
    harness = Harness()
    with pytest.raises(ValueError, match="hook"):
        harness.planner.set_choice(harness.context, None, "tool_1_hook_1")
    with pytest.raises(ValueError, match="hook"):
        PrologPlanner("tube", hook="tool_1_hook_1")


# tool_3 has a hook on the left (tool_3_hook_1) and one on the right (tool_3_hook_2), both at the back end.
def test_with_a_two_hook_tool_the_plan_uses_the_pinned_hook_only():
    t_tool = (tool("tool_3", **T_BACK),)
    for cube, hook in ((CUBE_LEFT, "tool_3_hook_1"), (CUBE_RIGHT, "tool_3_hook_2")):
        harness = Harness()
        harness.planner.set_choice(harness.context, "tool_3", hook)
        harness.observe(abstract_state_of("tube", record(cube=cube, tools=t_tool)))
        plan = harness.tick().plan
        assert [str(a) for a in plan if a.name in ("position_tool", "pull_cube")] == [
            f"position_tool(tool_3, {hook}, cube, tube)", f"pull_cube(tool_3, {hook}, cube, tube)"]
    # The hook on the wrong side pinned: no plan, although the other hook would do.
    harness = Harness()
    harness.planner.set_choice(harness.context, "tool_3", "tool_3_hook_2")
    harness.observe(abstract_state_of("tube", record(cube=CUBE_LEFT, tools=t_tool)))
    assert harness.tick().reason == "no_tool_satisfies(tool_pose)"


def test_restricted_to_choice_leaves_out_the_other_tools_and_hooks():
    state = abstract_state_of("tube", record())
    kept = restricted_to_choice(state, "tool_3", "tool_3_hook_2")
    mentioned = {a for t in kept for a in t.args}
    assert {"tool_3", "tool_3_grasp_1", "tool_3_grasp_2", "tool_3_hook_2", "cube", "tube"} <= mentioned
    assert not mentioned & {"tool_1", "tool_2", "tool_3_hook_1", "tool_4_grasp_1"}
    assert set(restricted_to_choice(state, "tool_3")) >= {t for t in state if "tool_3_hook_1" in t.args}


def test_a_chosen_grasp_leaves_out_the_other_grasps_handle_unless_the_tool_is_held_so():
    state = abstract_state_of("tube", record())
    kept = restricted_to_choice(state, "tool_5", "tool_5_hook_1", "tool_5_grasp_2")
    mentioned = {a for t in kept for a in t.args}
    assert "tool_5_grasp_2" in mentioned and "tool_5_grasp_1" not in mentioned
    held = abstract_state_of("tube", record(held="tool_5"))  # held in grasp 1: that handle stays, to plan a regrasp
    assert "tool_5_grasp_1" in {a for t in restricted_to_choice(held, "tool_5", None, "tool_5_grasp_2")
                                for a in t.args}


def test_the_planner_takes_a_front_hook_by_its_other_end():
    """tool_5's hook is at the front on the left; held at its +x end (grasp 2), it is at the back on the right,
    against a cube on the right."""
    harness = Harness()
    harness.planner.set_choice(harness.context, "tool_5")
    harness.observe(abstract_state_of("tube", record(cube=CUBE_RIGHT, tools=(tool("tool_5", **HOOK_LEFT_FRONT),))))
    plan = [str(a) for a in harness.tick().plan]
    assert plan[:2] == ["find_tool(tool_5, tool_5_grasp_2)", "grip_tool(tool_5, tool_5_grasp_2)"]

