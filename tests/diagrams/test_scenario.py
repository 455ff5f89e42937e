"""Scenario files: the shipped ones load; each kind of wrong scenario fails at load, naming field and value."""

import textwrap

import pytest

from diagrams.scenario import MODELS_DIR, LoadScenario, ScenarioError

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
