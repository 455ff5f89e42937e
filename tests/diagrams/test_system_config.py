"""What the systems are told of the scenario: the tools' one thickness, which perception and the behaviours share
(a second thickness is a clear error, not a guess), and the scene's heights and the cameras' rates as the
scenario gives them."""

import dataclasses as dc

import pytest

from diagrams.scenario import ScenarioError, ToolShape
from diagrams.system_config import behaviour_settings, scene_knowledge, tool_thickness
from systems.tool_geometry import grasp_height

from support.stations import default_scenario


def test_perception_and_the_behaviours_know_the_tools_one_thickness():
    scenario = default_scenario()
    (thickness,) = {shape.thickness for shape in scenario.shapes.values()}
    assert tool_thickness(scenario) == scene_knowledge(scenario).tool_thickness == thickness
    assert behaviour_settings(scenario).grasp_height == grasp_height(thickness)
    assert tool_thickness(dc.replace(scenario, shapes={})) == ToolShape().thickness
    name = scenario.tools[0].name
    thick = dc.replace(scenario, shapes={**scenario.shapes, name: dc.replace(scenario.shapes[name], thickness=0.02)})
    for told in (scene_knowledge, behaviour_settings):
        with pytest.raises(ScenarioError, match=r"one tool thickness.*\[0\.015, 0\.02\]"):
            told(thick)


def test_the_scene_heights_and_the_look_period_are_the_scenarios():
    scenario = default_scenario()
    scenario.global_camera.fps = 4.0
    tube, top = scenario.tube, scenario.table.top_z
    knowledge, settings = scene_knowledge(scenario), behaviour_settings(scenario)
    assert knowledge.table_z == settings.table_z == top
    assert knowledge.tube_floor_z == top + tube.floor_thickness
    assert knowledge.tube_top_z == top + tube.floor_thickness + tube.wall_height
    assert settings.transport_height > tube.floor_thickness + tube.wall_height  # above the walls
    assert settings.look_period == 0.25
