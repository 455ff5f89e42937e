"""The reach task's world: the zone drawn on the table (a visual alone), the wall and the cube resting against each
other, the IK world keeping clear of the wall; and the random reach layouts: reproducible, valid, in view, the cube
out of the arm's reach and within a held tool's."""

import dataclasses as dc

import numpy as np
from pydrake.common.yaml import yaml_dump_typed

from diagrams.experiments.placement import ToolRoom, pull_way
from diagrams.experiments.randomize import CUBE_RADIUS, randomized_scenario
from diagrams.experiments.reach import ArmReach, layout_record
from diagrams.scenario import MODELS_DIR, Scenario
from diagrams.scenario_checks import check_scenario
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import footprints_distance, task_footprints, tool_boxes
from diagrams.system_config import MakeIkWorld
from systems.messages import GRASPS

from support.stations import displacements, station_at_rest

REACH = MODELS_DIR / "scenarios" / "reach.yaml"


def test_the_zone_is_drawn_and_the_wall_and_the_cube_rest_against_each_other_for_2s():
    scenario = LoadScenario(REACH)
    station, simulator = station_at_rest(scenario)
    plant = station.GetSubsystemByName("plant")
    zone = plant.GetBodyByName("zone")
    inspector = station.GetSubsystemByName("scene_graph").model_inspector()
    drawn = inspector.GetGeometries(plant.GetBodyFrameIdOrThrow(zone.index()))
    assert drawn and not plant.GetCollisionGeometriesForBody(zone)  # nothing to collide with: the cube slides over
    assert all(inspector.GetProximityProperties(g) is None for g in drawn)
    assert not plant.HasBodyNamed("tube") and plant.GetBodyByName("wall").default_mass() == scenario.wall.mass
    names = ["cube", "wall"] + [t.name for t in scenario.tools]
    for name, moved in displacements(station, simulator, names, 2.0).items():
        assert moved < 1e-3, f"{name} moved {moved * 1000:.2f} mm"


def test_the_ik_world_holds_the_wall_and_no_tube():
    _, plant = MakeIkWorld(LoadScenario(REACH))
    assert plant.HasBodyNamed("wall") and not plant.HasBodyNamed("tube")


def dump(scenario) -> str:
    return yaml_dump_typed(scenario, schema=Scenario)


def test_random_reach_layouts_are_reproducible_valid_in_view_and_out_of_reach():
    scenario = LoadScenario(REACH)
    before = dump(scenario)
    arm = ArmReach(scenario)
    room = ToolRoom(scenario)
    layouts = [randomized_scenario(scenario, seed, reach=arm) for seed in range(4)]
    assert dump(scenario) == before  # the input is left alone
    assert dump(randomized_scenario(scenario, 2, reach=ArmReach(scenario))) == dump(layouts[2])
    assert len({dump(layout) for layout in layouts}) == 4
    assert {layout.cube.side for layout in layouts} == {"left", "right"}
    for layout in layouts:
        check_scenario(layout)
        cube = arm.cube_reach(layout)
        assert cube.over_cube and cube.hooks and not any(cube.hooks.values()), cube
        grasps = arm.reach(layout_record(layout)).grasps  # every tool can be taken in some grasp
        assert all(any(not grasps[(t.name, g)] for g in GRASPS) for t in layout.tools), grasps
        radius = np.linalg.norm(np.array([layout.zone.x, layout.zone.y]) - arm.shoulder)
        assert radius < CUBE_RADIUS[0]  # the zone nearer the robot than the cube
        assert all(room.in_view(polygons) for _, polygons in task_footprints(layout))
        way = [pull_way(layout.zone, layout.cube)]
        for placement in layout.tools:
            footprint = tool_boxes(placement, layout.shapes[placement.name])
            assert room.in_view(footprint) and footprints_distance(footprint, way) >= 0.03


def test_a_cube_within_the_arms_reach_or_beyond_a_held_tools_is_no_reach_layout():
    scenario = LoadScenario(REACH)
    arm = ArmReach(scenario)
    assert arm.cube_reach(scenario).suits
    near, far = (dc.replace(scenario, cube=dc.replace(scenario.cube, depth=depth)) for depth in (0.0, 0.25))
    assert not arm.cube_reach(near).over_cube  # over the cube's top the arm reaches it
    assert all(arm.cube_reach(far).hooks.values())  # no tool held at its grasp gets its hook behind it
    # Every back hook on the wall's side of the reach tool sets, the front hook turned to be one among them.
    assert set(arm.cube_reach(scenario).hooks) == {"hook_left_back", "hooks_both_back", "narrow_hook_left_back",
                                                   "narrow_hooks_both_back", "narrow_hook_right_front"}


def test_the_ways_of_the_reach_scene_are_the_hooks_on_the_walls_side():
    """reach.yaml, the wall on the cube's left: the solver puts a left hook behind the cube with its handle on the open
    side, and the arm can carry the placement and the drag out; a right hook at the back, in grasp 1, is on the
    wrong side for the solver."""
    reach = ArmReach(LoadScenario(REACH)).reach(layout_record(LoadScenario(REACH)))
    ways = {(w.use.tool, w.use.grasp, w.use.hook): w for w in reach.ways}
    assert ways[("tool_a", 1, "tool_a_hook_1")].possible, ways[("tool_a", 1, "tool_a_hook_1")]
    assert ways[("tool_b", 1, "tool_b_hook_1")].geometry == "the hook is not on the cube's side"
    assert reach.possible and not reach.out_of_reach
