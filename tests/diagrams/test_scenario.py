"""Scenario files: the shipped ones load; each kind of wrong scenario fails at load, naming field and value."""

import dataclasses as dc
import textwrap

import numpy as np
import pytest

from diagrams.experiments.parallel import scenario_from_text, scenario_text
from diagrams.scenario import MODELS_DIR, ScenarioError, Tube, Wall, Zone
from diagrams.scenario_checks import check_scenario
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import scene_cube_pose, wall_pose
from systems.baxter_names import GRIPPER_MAX_OPENING

SCENARIOS = sorted((MODELS_DIR / "scenarios").glob("*.yaml"))

VALID = """
tool_sets: [package://tooluse/tools/wide_hooks.yaml]
tools:
  - {name: hook, shape: hook_left_back, x: 0.55, y: -0.35}
  - {name: stick, shape: stick, x: 0.55, y: -0.55}
"""


def write(tmp_path, text: str):
    path = tmp_path / "scenario.yaml"
    path.write_text(textwrap.dedent(text))
    return path


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.name)
def test_shipped_scenarios_load(path):
    scenario = LoadScenario(path)
    assert scenario.tools and set(scenario.shapes) == {t.name for t in scenario.tools}


def test_a_valid_scenario_resolves_tool_shapes(tmp_path):
    scenario = LoadScenario(write(tmp_path, VALID))
    assert scenario.shapes["hook"].hooks[0].side == "left"
    assert scenario.shapes["stick"].hooks == []


@pytest.mark.parametrize("text, words", [
    # an unknown key
    ("cube: {side: left, depht: 0.05}", ["cube.depht", "unknown"]),
    ("colour: red", ["colour", "unknown"]),
    ("tools: [{name: a, shape: stick, x: 0.5, y: -0.4, weight: 1}]", ["tools[0].weight"]),
    # a value of the wrong type
    ("cube: {depth: deep}", ["cube.depth", "'deep'"]),
    ("tube: 5", ["tube", "5"]),
    # the cube outside the tube
    ("cube: {depth: 0.22}", ["cube.depth", "0.22", "outside the tube"]),
    ("cube: {size: 0.13}", ["cube.size", "0.13"]),
    ("cube: {side: middle}", ["cube.side", "'middle'"]),
    # two objects on top of each other
    (VALID.replace("y: -0.55", "y: -0.36"), ["tools[1] (stick)", "on top of", "tools[0] (hook)"]),
    (VALID.replace("x: 0.55, y: -0.35", "x: 0.60, y: -0.12"), ["tools[0] (hook)", "on top of", "tube"]),
    # negative or zero sizes
    ("tube: {inner_width: -0.1}", ["tube.inner_width", "-0.1"]),
    ("tube: {wall_height: 0}", ["tube.wall_height", "0"]),
    ("cube: {size: 0.0}", ["cube.size", "0.0"]),
    ("global_camera: {width: 0}", ["global_camera.width", "0"]),
    ("light: {intensity: -1}", ["light.intensity", "-1"]),
    # references that do not resolve
    ("tool_sets: [package://tooluse/tools/none.yaml]", ["tool_sets[0]", "none.yaml"]),
    ("tools: [{name: a, shape: spoon}]", ["tools[0].shape", "'spoon'"]),
    (VALID + "teacher_tool: hammer\n", ["teacher_tool", "'hammer'"]),
    # angles
    (VALID.replace("y: -0.35}", "y: -0.35, yaw_deg: north}"), ["tools[0].yaw_deg", "must be a number", "'north'"]),
    (VALID.replace("y: -0.35}", "y: -0.35, yaw_deg: 200}"), ["tools[0].yaw_deg", "-180 to 180", "200"]),
    ("tube: {yaw_deg: [1]}", ["tube.yaw_deg", "must be a number", "[1]"]),
    ("tube: {yaw_deg: -181.5}", ["tube.yaw_deg", "-181.5"]),
    # footprints as they lie, rotated: both along y, the two tools overlap (square to W they would not)
    (VALID.replace("y: -0.35}", "y: -0.35, yaw_deg: 90}").replace("y: -0.55}", "y: -0.55, yaw_deg: 90}"),
     ["tools[1] (stick)", "on top of", "tools[0] (hook)", "rotated"]),
    # the tube turned a quarter about its mouth runs into the tool beside it
    (VALID.replace("y: -0.35}", "y: -0.40}") + "tube: {mouth_x: 0.55, center_y: -0.12, yaw_deg: -90}\n",
     ["tools[0] (hook)", "on top of", "tube"]),
    (VALID.replace("x: 0.55, y: -0.35}", "x: 0.35, y: -0.35, yaw_deg: 60}"), ["tools[0] (hook)", "not on the table"]),
])
def test_wrong_scenarios_fail_naming_the_field_and_value(tmp_path, text, words):
    with pytest.raises(ScenarioError) as error:
        LoadScenario(write(tmp_path, text))
    for word in words:
        assert word in str(error.value), str(error.value)


def test_tool_shape_with_a_negative_size_is_named(tmp_path):
    tools = tmp_path / "tools.yaml"
    tools.write_text("tools:\n  bent: {handle_length: 0.3, hooks: [{length: -0.05, side: left}]}\n")
    path = write(tmp_path, f"tool_sets: [{tools}]\ntools: [{{name: t, shape: bent, x: 0.55, y: -0.4}}]\n")
    expected = r"tool 'bent' \(tools\[0\]\)\.hooks\[0\]\.length must be a positive number, got -0.05"
    with pytest.raises(ScenarioError, match=expected):
        LoadScenario(path)


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(ScenarioError, match="nothing.yaml"):
        LoadScenario(tmp_path / "nothing.yaml")


def tool_set(tmp_path, text: str):
    tools = tmp_path / "tools.yaml"
    tools.write_text(textwrap.dedent(text))
    return tools


@pytest.mark.parametrize("hooks, words", [
    ("[{length: 0.05, width: 0.02, at: 0.31, side: left}]", ["hooks[0].at 0.31", "off the handle", "0.01 to 0.29"]),
    ("[{length: 0.05, width: 0.02, at: 0.005, side: left}]", ["hooks[0].at 0.005", "off the handle"]),
    ("[{length: 0.05, width: 0.02, at: far, side: left}]", ["hooks[0].at", "must be a number", "'far'"]),
    ("[{length: 0.05, at: 0.1, end: back}]", ["hooks[0]", "both at (0.1) and end ('back')"]),
    ("[{length: 0.05, end: top}]", ["hooks[0].end", "'top'"]),
    ("[{length: 0.20}]", ["hooks[0].length 0.2", "longer than a hook may be (0.15 m)"]),
    ("[{at: 0.05, side: left}, {at: 0.06, side: both}]", ["hooks[1] overlaps", "hooks[0] on the left side"]),
])
def test_a_hook_must_lie_on_its_handle_apart_from_the_others(tmp_path, hooks, words):
    tools = tool_set(tmp_path, f"tools:\n  bent: {{handle_length: 0.3, hooks: {hooks}}}\n")
    path = write(tmp_path, f"tool_sets: [{tools}]\ntools: [{{name: t, shape: bent, x: 0.55, y: -0.4}}]\n")
    with pytest.raises(ScenarioError) as error:
        LoadScenario(path)
    for word in words:
        assert word in str(error.value), str(error.value)


def test_hooks_anywhere_on_either_side_a_handle_wider_than_the_gripper_and_turned_tools_load(tmp_path):
    tools = tool_set(tmp_path, """
        tools:
          rake: {handle_length: 0.3, hooks: [{length: 0.04, width: 0.015, at: 0.02, side: both},
                                             {length: 0.04, width: 0.015, at: 0.12, side: both}]}
          long: {handle_length: 0.3, hooks: [{length: 0.15, width: 0.02, end: middle, side: left}]}
          thick: {handle_length: 0.3, handle_width: 0.05}
        """)
    # Two tools side by side, turned 45 degrees, 7 cm apart: their boxes in W overlap, their footprints do not.
    path = write(tmp_path, f"""
        tool_sets: [{tools}]
        tube: {{yaw_deg: 30}}
        tools:
          - {{name: rake, shape: rake, x: 0.50, y: -0.40, yaw_deg: -170}}
          - {{name: long, shape: long, x: 0.75, y: -0.75, yaw_deg: 45}}
          - {{name: thick, shape: thick, x: 0.80, y: -0.80, yaw_deg: 45}}
        """)
    scenario = LoadScenario(path)
    assert scenario.tube.yaw_deg == 30 and [t.yaw_deg for t in scenario.tools] == [-170, 45, 45]
    assert [h.at for h in scenario.shapes["rake"].hooks] == [0.02, 0.12]
    assert scenario.shapes["thick"].handle_width > GRIPPER_MAX_OPENING


REACH = "task: reach\n" + VALID


def test_a_reach_scenario_has_a_zone_and_a_wall_and_no_tube(tmp_path):
    scenario = LoadScenario(MODELS_DIR / "scenarios" / "reach.yaml")
    assert scenario.task == "reach" and scenario.tube is None
    assert scenario.zone.yaw_deg == 15.0 and scenario.wall.height < scenario.cube.size
    # Left out, the reach task's fields take their defaults; a tube scenario has none of them.
    bare = LoadScenario(write(tmp_path, REACH))
    assert bare.zone == Zone() and bare.wall == Wall() and bare.tube is None
    tube = LoadScenario(MODELS_DIR / "scenarios" / "default.yaml")
    assert tube.task == "tube" and tube.zone is None and tube.wall is None and tube.tube is not None


@pytest.mark.parametrize("name", ["default.yaml", "reach.yaml"])
def test_a_scenario_read_back_from_its_text_is_the_same(name):
    """As a worker reads it (diagrams/experiments/parallel.py): a reach scenario gets no tube back."""
    scenario = LoadScenario(MODELS_DIR / "scenarios" / name)
    again = scenario_from_text(scenario_text(scenario))
    assert again.task == scenario.task and again.tube == scenario.tube
    assert (again.zone, again.wall, again.cube) == (scenario.zone, scenario.wall, scenario.cube)


def test_the_reach_scene_stands_where_its_fields_put_it(tmp_path):
    scenario = LoadScenario(write(tmp_path, REACH + "zone: {x: 0.6, y: -0.1, yaw_deg: 90, length: 0.1}\n"
                                                    "cube: {depth: 0.05, side: right}\n"))
    cube, wall = scene_cube_pose(scenario), wall_pose(scenario.zone, scenario.cube, scenario.wall)
    # Along the zone's +x (W's +y): its far edge at y -0.05, the cube's near face 0.05 beyond, its centre 0.025
    # further; the wall on the cube's right (W's +x here), its far end flush with the cube's far face.
    assert (cube.x, cube.y) == pytest.approx((0.6, 0.025)) and cube.yaw == pytest.approx(np.pi / 2)
    assert (wall.x, wall.y) == pytest.approx((0.6 + 0.025 + 0.015, 0.05 - 0.04))


@pytest.mark.parametrize("text, words", [
    ("task: hammer\n" + VALID, ["task", "'hammer'"]),
    (REACH + "tube: {mouth_x: 0.6}\n", ["tube", "tube task", "'reach'"]),
    (VALID + "zone: {x: 0.7}\n", ["zone", "reach task", "'tube'"]),
    (VALID + "wall: {height: 0.02}\n", ["wall", "reach task", "'tube'"]),
    (REACH + "wall: {height: 0.06}\n", ["wall.height", "0.06", "low"]),
    (REACH + "wall: {mass: 0}\n", ["wall.mass", "0"]),
    (REACH + "zone: {color: [0.80, 0.74, 0.62, 1.0]}\n", ["zone.color", "grey level"]),
    (REACH + "wall: {color: [0.45, 0.47, 0.50, 1.0]}\n", ["wall.color", "grey level"]),
    (REACH + "zone: {width: -0.2}\n", ["zone.width", "-0.2"]),
    (REACH + "zone: {yaw_deg: 270}\n", ["zone.yaw_deg", "270"]),
    (REACH + "cube: {depth: -0.01}\n", ["cube.depth", "-0.01"]),
    (REACH + "cube: {side: middle}\n", ["cube.side", "'middle'"]),
    # the wall reaching back onto the zone, the cube off the table, a tool on the drawn zone
    (REACH + "wall: {length: 0.3}\n", ["wall", "on top of", "zone"]),
    (REACH + "cube: {depth: 0.4}\n", ["wall", "not on the table"]),
    (REACH.replace("x: 0.55, y: -0.35", "x: 0.72, y: -0.08, yaw_deg: 15"),
     ["tools[0] (hook)", "on top of", "zone"]),
])
def test_wrong_reach_scenarios_fail_naming_the_field_and_value(tmp_path, text, words):
    with pytest.raises(ScenarioError) as error:
        LoadScenario(write(tmp_path, text))
    for word in words:
        assert word in str(error.value), (word, str(error.value))
    assert "\n" not in str(error.value)


def test_a_scenario_built_in_python_needs_its_tasks_fields():
    scenario = LoadScenario(MODELS_DIR / "scenarios" / "reach.yaml")
    for field, value, words in (("wall", None, "wall is missing"), ("tube", Tube(), "tube is no field of the reach")):
        broken = dc.replace(scenario, **{field: value})
        with pytest.raises(ScenarioError, match=words):
            check_scenario(broken)
