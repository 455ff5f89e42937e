"""The design of a tool from the learned hypothesis: the design meets every constraint as written out,
its STL is one watertight solid of the designed size, the scene comes from perception's record, the printed
tool's place is free and reachable, and an impossible tube names its constraints. The episodes with the printed
tool are in tests/diagrams/apps/test_design_command.py."""

import dataclasses as dc
from pathlib import Path

import numpy as np
import pytest
import trimesh

from diagrams.experiments.design import (
    PLACE_GAP,
    DesignError,
    check_tool,
    design_limits,
    design_tool,
    free_place,
    perceived_scene,
    printed_scenario,
    read_version_space,
    tool_term_of_shape,
    with_printed_tool,
)
from diagrams.experiments.placement import VIEW_MARGIN, mouth_way
from diagrams.experiments.reach import ArmReach
from diagrams.experiments.tool_files import write_stl, write_tool_set
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import footprints_distance, on_table, tool_boxes, tube_outline
from diagrams.system_config import camera_model, global_camera_pose
from systems.baxter_names import FINGERTIP_OVERLAP, GRIPPER_MAX_OPENING
from systems.messages import Box2, DetectedObject, PrimitiveStates, Term
from systems.perception.camera import Projector
from systems.tool_geometry import GRASP_OFFSET

from support.hypotheses import SHORT_HYPOTHESIS

HYPOTHESIS = SHORT_HYPOTHESIS
DESIGN = MODELS_DIR / "scenarios" / "design.yaml"
THICKNESS = 0.015
# The scene as perception measured it in design.yaml's first look (tooluse design prints it), on either wall.
PERCEIVED = {side: Term("scene", (0.2495, 0.122, 0.053, side, 0.077)) for side in ("left", "right")}


@pytest.fixture(scope="module")
def space():
    return read_version_space(HYPOTHESIS)


def shape_as_written(tool, tmp_path: Path):
    """The designed tool as a scenario reads it back from its tool-set file, placed on design.yaml's table."""
    tool_set = tmp_path / "tool.yaml"
    write_tool_set(tool_set, "designed", tool.shape(), "a test")
    printed = printed_scenario(DESIGN, LoadScenario(DESIGN), tool_set, "designed", (0.60, -0.62))
    return printed.shapes["printed"]


@pytest.mark.parametrize("side", ["right", "left"])
def test_the_design_as_written_out_meets_every_constraint(space, side, tmp_path):
    scene, limits = PERCEIVED[side], design_limits(THICKNESS)
    tool = design_tool(space, scene, limits)
    shape = shape_as_written(tool, tmp_path)
    assert check_tool(space, scene, limits, tool_term_of_shape(shape)).name == "fits"
    # The hook at the back: its centre half its width from the handle's back end, its back face flush with it.
    assert tool.hook_side == side and shape.hooks[0].at == pytest.approx(shape.hooks[0].width / 2)
    assert tool.minimality == "least"
    # The robot's limits, said again here from its facts.
    assert tool.handle_width <= GRIPPER_MAX_OPENING - FINGERTIP_OVERLAP
    assert tool.placement[0] - tool.handle_length / 2 <= -(GRASP_OFFSET + 0.008)  # the fingertips out of the tube
    assert tool.hook_length >= 0.053  # across the cube's back face
    # What learning never tested is said, not hidden: h_s's touching is not in h_g.
    assert "touching(hook, cube, back)" in tool.assumptions
    assert "attached_end(handle, hook, back)" not in tool.assumptions  # learned: in h_g


def test_a_tool_off_the_design_breaks_a_named_constraint(space, tmp_path):
    scene, limits = PERCEIVED["right"], design_limits(THICKNESS)
    tool = design_tool(space, scene, limits)
    short_hook = dc.replace(tool, hook_length=tool.hook_length - 0.005)
    result = check_tool(space, scene, limits, short_hook.term())
    assert result.name == "no_design"
    assert "hook_spans_cube" in str(result)
    too_wide = dc.replace(tool, handle_width=0.035)
    assert "gripper_holds(handle)" in str(check_tool(space, scene, limits, too_wide.term()))


def test_the_stl_is_one_watertight_solid_of_the_designed_size(space, tmp_path):
    tool = design_tool(space, PERCEIVED["right"], design_limits(THICKNESS))
    path = tmp_path / "tool.stl"
    write_stl(path, tool.shape())
    mesh = trimesh.load(path, file_type="stl")
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.euler_number == 2  # one closed solid without holes, not two boxes side by side
    expected = 1000 * np.array([tool.handle_length, tool.handle_width + tool.hook_length, tool.thickness])
    np.testing.assert_allclose(mesh.extents, expected, atol=0.1)
    assert mesh.volume == pytest.approx(1e9 * tool.volume, rel=1e-6)


def test_an_impossible_tube_names_the_constraints_that_conflict(space):
    narrow = Term("scene", (0.25, 0.065, 0.05, "right", 0.08))  # 15 mm beside the cube: no handle fits there
    with pytest.raises(DesignError, match=r"least_width\(handle\).*between_walls.*beside_cube") as raised:
        design_tool(space, narrow, design_limits(THICKNESS))
    assert "\n" not in str(raised.value)


def test_the_scene_is_what_perception_measured_in_the_tubes_frame():
    tube = DetectedObject.square_to_world("tube", "tube", Box2(0.60, -0.204, 0.862, -0.036),
                                          free_space=Box2(0.60, -0.18, 0.85, -0.06))
    cube = DetectedObject.square_to_world("cube", "cube", Box2(0.68, -0.18, 0.73, -0.13))
    scene = perceived_scene(PrimitiveStates(objects=(cube, tube)))
    assert scene.name == "scene" and scene.args[3] == "right"
    np.testing.assert_allclose([scene.args[i] for i in (0, 1, 2, 4)], [0.25, 0.12, 0.05, 0.08], atol=1e-9)
    with pytest.raises(DesignError, match="perception: too dark"):
        perceived_scene(PrimitiveStates(valid=False, reason="too dark"))
    with pytest.raises(DesignError, match=r"0 cube\(s\)"):
        perceived_scene(PrimitiveStates(objects=(tube,)))


def test_the_printed_tool_lies_free_in_view_and_within_the_right_arms_reach(space):
    scenario = LoadScenario(DESIGN)
    shape = design_tool(space, PERCEIVED["right"], design_limits(THICKNESS)).shape()
    place = free_place(scenario, shape)
    layout = with_printed_tool(scenario, shape, place)
    mine = tool_boxes(layout.tools[-1], shape)
    assert on_table(mine, scenario.table)
    assert footprints_distance(mine, [tube_outline(scenario.tube)]) >= PLACE_GAP
    assert footprints_distance(mine, [mouth_way(scenario.tube)]) >= PLACE_GAP
    for p in scenario.tools:
        assert footprints_distance(mine, tool_boxes(p, scenario.shapes[p.name])) >= PLACE_GAP
    camera = Projector(camera_model(scenario.global_camera), global_camera_pose(scenario.global_camera))
    assert camera.sees(np.concatenate(mine), scenario.table.top_z + THICKNESS, VIEW_MARGIN)
    assert ArmReach(scenario).graspable(layout, len(layout.tools) - 1)
    # A tool longer than the table has no place on it.
    with pytest.raises(DesignError, match="no free place"):
        free_place(scenario, dc.replace(shape, handle_length=0.75))
