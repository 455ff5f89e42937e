"""Random placements of the tube (or the reach task's zone, cube and wall), the cube and the tools: the same world
with everything moved and turned, reproducibly.

`randomized_scenario(scenario, seed)` returns a copy of the scenario (the input is never changed) with, in the
tube task,
- the tube's mouth at a random x and y, within TUBE_MOUTH_X and TUBE_CENTER_Y, its axis turned by a random yaw
  within TUBE_YAW_DEG of W's x: reachable by the right arm and well inside the global camera's view;
- the cube against a random wall (left or right) at a random depth, anywhere from the mouth to the back wall;
and in the reach task
- the cube at a random bearing (REACH_BEARING_DEG) and distance (CUBE_RADIUS) from the right shoulder's axis,
  beyond the arm's reach pointing down and within a held tool's; the zone's axis turned by a random yaw within
  ZONE_TURN_DEG of that bearing, its far edge a random depth (CUBE_DEPTH) before the cube; the wall against a
  random side of the cube. Kept only where inverse kinematics says so (ArmReach.cube_reach): the arm cannot take
  the cube, and every tool of the reach tool sets with a back hook on the wall's side can be held with its hook
  behind the cube and pull it to the zone's centre; and where the zone, the wall and the cube are in the global
  camera's view;
- every tool of the scenario (whatever its shape) at a random place and a random yaw (any angle) on the table in
  TOOL_AREA, where it has room (diagrams/experiments/placement.py): in the global camera's view, TOOL_GAP from the
  others and TUBE_GAP from the tube (TOOL_GAP from the reach task's pull way: the zone, the cube, the wall and
  the way the held tool takes between them), and, given the arm's reach, where the arm can take it. The way into
  the tube's mouth is not kept free: a tool may lie in front of it.
The draws come from numpy's Generator seeded with `seed`; a placement that `check_scenario` rejects, with objects
too close or off the table, or that `accept` turns down (the place for what the scenario cannot check itself, such
as whether the arm can work in the layout), is drawn again from the same generator, so a seed always gives the
same scenario.
`workable_scenario(scenario, seed)` keeps only layouts the right arm can work in: the grasp of every tool, and the
placement and pull of every hook that can take the cube out at its depth, planned with the IK controller's own
solver in its world (diagrams/experiments/reach.py).
`with_cube(scenario, side, depth)` is the same world with the cube moved, as after a successful trial.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable

import numpy as np

from diagrams.experiments.placement import ToolRoom, pull_way
from diagrams.experiments.reach import ArmReach
from diagrams.scenario import Scenario, ScenarioError
from diagrams.scenario_checks import check_scenario
from diagrams.scene_geometry import task_footprints, tool_boxes, tube_outline

TUBE_MOUTH_X = (0.55, 0.65)
TUBE_CENTER_Y = (-0.25, -0.05)
TUBE_YAW_DEG = 45.0
TOOL_AREA = ((0.33, 0.97), (-0.92, 0.08))  # (x range, y range) of a tool's whole footprint
# Gaps between footprints, wider than check_scenario's so that every object is seen on its own: from above, the
# tube's walls lean out by up to a few centimetres in the global camera's perspective.
TOOL_GAP = 0.03
TUBE_GAP = 0.05
REACH_BEARING_DEG = (-30.0, 10.0)  # from the right shoulder's axis, degrees counter-clockwise from W's x
CUBE_RADIUS = (0.82, 0.90)  # the arm reaches 0.79 m from that axis pointing down; a tool held 0.10 m from its
# near end reaches about 0.15 m further with its hook at the back
ZONE_TURN_DEG = 15.0
CUBE_DEPTH = (0.06, 0.12)  # the wall's near end (0.03 m before the cube's near face) stays off the zone
MAX_DRAWS = 200  # whole placements
PLACE_TRIES = 200  # places for one tool


def with_cube(scenario: Scenario, side: str, depth: float) -> Scenario:
    """A copy of the scenario with the cube against the `side` wall, its front face `depth` behind the mouth."""
    moved = copy.deepcopy(scenario)
    moved.cube.side, moved.cube.depth = side, float(depth)
    check_scenario(moved)
    return moved


def randomized_scenario(scenario: Scenario, seed: int, accept: Callable[[Scenario], bool] | None = None,
                        turned: bool = True, reach: ArmReach | None = None) -> Scenario:
    """A copy of the scenario with the tube, the cube and the tools placed at random (see the module's doc);
    `accept` has the last word on a layout (None: every layout that passes the checks); given the arm's `reach`, a
    tool's place where the arm cannot take it is drawn again. Not `turned`: every object square to W, no yaw
    drawn."""
    rng = np.random.default_rng(seed)
    room = ToolRoom(scenario, reach)
    arm = (reach or ArmReach(scenario)) if scenario.task == "reach" else None
    for _ in range(MAX_DRAWS):
        candidate = copy.deepcopy(scenario)
        candidate.seed = int(seed)
        if not (_draw_reach(candidate, rng, room, turned, arm) if arm else _draw(candidate, rng, room, turned)):
            continue
        try:
            check_scenario(candidate)
        except ScenarioError:
            continue
        if accept is None or accept(candidate):
            return candidate
    raise ScenarioError(f"no valid placement found in {MAX_DRAWS} draws for seed {seed}: the tools do not fit "
                        f"in TOOL_AREA {TOOL_AREA} beside the {'pull way' if arm else 'tube'}"
                        + (", or none was accepted" if accept else ""))


def workable_scenario(scenario: Scenario, seed: int, reach: ArmReach | None = None, turned: bool = True,
                      accept: Callable[[Scenario], bool] | None = None,
                      cubes: Callable[[Scenario], list[tuple[str, float]]] | None = None,
                      out_of_reach: bool = False) -> Scenario:
    """randomized_scenario's layout for the seed that the right arm can work in (ArmReach.workable, `reach` or one
    for the scenario) and `accept` takes; `cubes` gives the places of the cube (side, depth) a layout must be
    workable with (default: where the layout puts it). `out_of_reach`: a layout whose cube the arm cannot take out
    with any tool at hand is kept too (for the evaluation to report as such)."""
    reach = reach or ArmReach(scenario)

    def workable(layout: Scenario) -> bool:
        return ((accept is None or accept(layout))
                and reach.workable(layout, cubes(layout) if cubes else None, out_of_reach))
    return randomized_scenario(scenario, seed, accept=workable, turned=turned, reach=reach)


def _draw(s: Scenario, rng: np.random.Generator, room: ToolRoom, turned: bool) -> bool:
    """Places the tube and the cube, then each tool in turn where it has room beside what is already placed; False
    if the tube is out of view or a tool found no such place."""
    tube, cube = s.tube, s.cube
    tube.mouth_x = float(rng.uniform(*TUBE_MOUTH_X))
    tube.center_y = float(rng.uniform(*TUBE_CENTER_Y))
    if turned:
        tube.yaw_deg = float(rng.uniform(-TUBE_YAW_DEG, TUBE_YAW_DEG))
    cube.side = str(rng.choice(["left", "right"]))
    cube.depth = float(rng.uniform(0.0, tube.inner_length - cube.size))
    outline = tube_outline(tube)
    if not room.in_view([outline]):
        return False
    return _place_tools(s, rng, room, turned, [([outline], TUBE_GAP)])


def _draw_reach(s: Scenario, rng: np.random.Generator, room: ToolRoom, turned: bool, arm: ArmReach) -> bool:
    """Places the reach task's cube, zone and wall, then each tool in turn where it has room beside the pull way
    and what is already placed; False if the scene is out of view, the arm could take the cube or a tool could
    not pull it (ArmReach.cube_reach), or a tool found no place."""
    zone, cube = s.zone, s.cube
    bearing = math.radians(rng.uniform(*REACH_BEARING_DEG))
    radius = float(rng.uniform(*CUBE_RADIUS))
    zone.yaw_deg = float(math.degrees(bearing) + rng.uniform(-ZONE_TURN_DEG, ZONE_TURN_DEG)) if turned else 0.0
    cube.side = str(rng.choice(["left", "right"]))
    cube.depth = float(rng.uniform(*CUBE_DEPTH))
    x, y = arm.shoulder + radius * np.array([math.cos(bearing), math.sin(bearing)])
    back = zone.length / 2 + cube.depth + cube.size / 2  # from the zone's centre to the cube's, along its axis
    yaw = math.radians(zone.yaw_deg)
    zone.x, zone.y = float(x - back * math.cos(yaw)), float(y - back * math.sin(yaw))
    if not all(room.in_view(polygons) for _, polygons in task_footprints(s)) or not arm.cube_reach(s).suits:
        return False
    return _place_tools(s, rng, room, turned, [([pull_way(zone, cube)], TOOL_GAP)])


def _place_tools(s: Scenario, rng: np.random.Generator, room: ToolRoom, turned: bool, taken) -> bool:
    """Places each tool in turn where it has room beside the footprints `taken` and the tools placed before it;
    False if one found no such place."""
    (x_lo, x_hi), (y_lo, y_hi) = TOOL_AREA
    for index, placement in enumerate(s.tools):
        shape = s.shapes[placement.name]
        for _ in range(PLACE_TRIES):
            if turned:
                placement.yaw_deg = float(rng.uniform(-180.0, 180.0))
            placement.x = placement.y = 0.0
            # The footprint's corners relative to the handle's centre, at this yaw.
            corners = np.concatenate(tool_boxes(placement, shape))
            (dx0, dy0), (dx1, dy1) = corners.min(axis=0), corners.max(axis=0)
            placement.x = float(rng.uniform(x_lo - dx0, x_hi - dx1))
            placement.y = float(rng.uniform(y_lo - dy0, y_hi - dy1))
            if room.has_room(s, index, taken):
                break
        else:
            return False
        taken.append((tool_boxes(placement, shape), TOOL_GAP))
    return True
