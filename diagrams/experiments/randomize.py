"""Random placements of the tube, the cube and the tools: the same world with everything moved and turned,
reproducibly.

`randomized_scenario(scenario, seed)` returns a copy of the scenario (the input is never changed) with
- the tube's mouth at a random x and y, within TUBE_MOUTH_X and TUBE_CENTER_Y, its axis turned by a random yaw
  within TUBE_YAW_DEG of W's x: reachable by the right arm and well inside the global camera's view;
- the cube against a random wall (left or right) at a random depth, anywhere from the mouth to the back wall;
- every tool of the scenario (whatever its shape) at a random place and a random yaw (any angle) on the table in
  TOOL_AREA, where it has room (diagrams/experiments/placement.py): in the global camera's view, TOOL_GAP from the
  others and TUBE_GAP from the tube, and, given the arm's reach, where the arm can take it. The way into the
  tube's mouth is not kept free: a tool may lie in front of it.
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
from collections.abc import Callable

import numpy as np

from diagrams.experiments.placement import ToolRoom
from diagrams.experiments.reach import ArmReach
from diagrams.scenario import Scenario, ScenarioError
from diagrams.scenario_checks import check_scenario
from diagrams.scene_geometry import tool_boxes, tube_outline

TUBE_MOUTH_X = (0.55, 0.65)
TUBE_CENTER_Y = (-0.25, -0.05)
TUBE_YAW_DEG = 45.0
TOOL_AREA = ((0.33, 0.97), (-0.92, 0.08))  # (x range, y range) of a tool's whole footprint
# Gaps between footprints, wider than check_scenario's so that every object is seen on its own: from above, the
# tube's walls lean out by up to a few centimetres in the global camera's perspective.
TOOL_GAP = 0.03
TUBE_GAP = 0.05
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
    for _ in range(MAX_DRAWS):
        candidate = copy.deepcopy(scenario)
        candidate.seed = int(seed)
        if not _draw(candidate, rng, room, turned):
            continue
        try:
            check_scenario(candidate)
        except ScenarioError:
            continue
        if accept is None or accept(candidate):
            return candidate
    raise ScenarioError(f"no valid placement found in {MAX_DRAWS} draws for seed {seed}: the tools do not fit "
                        f"in TOOL_AREA {TOOL_AREA} beside the tube" + (", or none was accepted" if accept else ""))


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
    taken = [([outline], TUBE_GAP)]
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
