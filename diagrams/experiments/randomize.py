"""Random placements of the tube, the cube and the tools: the same world with everything moved, reproducibly.

`randomized_scenario(scenario, seed)` returns a copy of the scenario (the input is never changed) with
- the tube's mouth at a random x and its axis at a random y, within TUBE_MOUTH_X and TUBE_CENTER_Y: reachable
  by the right arm and well inside the global camera's view;
- the cube against a random wall (left or right) at a random depth, anywhere from the mouth to the back wall;
- every tool of the scenario (whatever its shape) at a random place on the table in TOOL_AREA, in the global
  camera's view, TOOL_GAP from the others and TUBE_GAP from the tube, and out of the lane in front of the
  tube's mouth (where the cube comes out).
The draws come from numpy's Generator seeded with `seed`; a placement that `check_scenario` rejects, or with
objects too close or out of view, is drawn again from the same generator, so a seed always gives the same
scenario.
`with_cube(scenario, side, depth)` is the same world with the cube moved, as after a successful trial.
"""

from __future__ import annotations

import copy

import numpy as np

from diagrams.scenario import Scenario, ScenarioError, check_scenario
from diagrams.station import camera_model, global_camera_pose
from systems.scene_geometry import tool_footprint, tube_footprint

TUBE_MOUTH_X = (0.55, 0.65)
TUBE_CENTER_Y = (-0.25, -0.05)
TOOL_AREA = ((0.33, 0.97), (-0.92, 0.08))  # (x range, y range) of a tool's whole footprint
VIEW_MARGIN = 20  # pixels: every object is this far inside the global camera's image...
VIEW_HEIGHT = 0.07  # ...from the table up to this height (the tube's walls)
MOUTH_LANE = 0.03  # a tool keeps this far from the lane in front of the tube's mouth (sideways)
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


def randomized_scenario(scenario: Scenario, seed: int) -> Scenario:
    """A copy of the scenario with the tube, the cube and the tools placed at random (see the module's doc)."""
    rng = np.random.default_rng(seed)
    for _ in range(MAX_DRAWS):
        candidate = copy.deepcopy(scenario)
        candidate.seed = int(seed)
        if not _draw(candidate, rng):
            continue
        try:
            check_scenario(candidate)
        except ScenarioError:
            continue
        return candidate
    raise ScenarioError(f"no valid placement found in {MAX_DRAWS} draws for seed {seed}: the tools do not fit "
                        f"in TOOL_AREA {TOOL_AREA} beside the tube")


def _draw(s: Scenario, rng: np.random.Generator) -> bool:
    """Places the tube and the cube, then each tool in turn where it keeps its distances from what is already
    placed; False if a tool found no such place."""
    tube, cube = s.tube, s.cube
    tube.mouth_x = float(rng.uniform(*TUBE_MOUTH_X))
    tube.center_y = float(rng.uniform(*TUBE_CENTER_Y))
    cube.side = str(rng.choice(["left", "right"]))
    cube.depth = float(rng.uniform(0.0, tube.inner_length - cube.size))
    tube_box = tube_footprint(tube)
    if not _in_view(s, tube_box):
        return False
    # The lane in front of the mouth, where the cube comes out, is kept free.
    lane = (-np.inf, tube_box[1] - MOUTH_LANE, tube.mouth_x, tube_box[3] + MOUTH_LANE)
    placed = [(tube_box, TUBE_GAP), (lane, 0.0)]
    (x_lo, x_hi), (y_lo, y_hi) = TOOL_AREA
    for placement in s.tools:
        x0, y0, x1, y1 = tool_footprint(placement, s.shapes[placement.name])
        # Offsets of the footprint from the placement point (the handle's centre).
        dx0, dy0, dx1, dy1 = x0 - placement.x, y0 - placement.y, x1 - placement.x, y1 - placement.y
        for _ in range(PLACE_TRIES):
            x = float(rng.uniform(x_lo - dx0, x_hi - dx1))
            y = float(rng.uniform(y_lo - dy0, y_hi - dy1))
            box = (x + dx0, y + dy0, x + dx1, y + dy1)
            if _in_view(s, box) and not any(_closer_than(box, other, gap) for other, gap in placed):
                break
        else:
            return False
        placement.x, placement.y = x, y
        placed.append((box, TOOL_GAP))
    return True


def _closer_than(a, b, gap: float) -> bool:
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def _in_view(s: Scenario, box) -> bool:
    """Whether a footprint's corners, on the table and VIEW_HEIGHT above it, are in the global camera's image
    with VIEW_MARGIN pixels to spare."""
    camera = camera_model(s.global_camera)
    X_CW = global_camera_pose(s.global_camera).inverse()
    cx, cy = camera.cx, camera.cy
    for z in (s.table.top_z, s.table.top_z + VIEW_HEIGHT):
        for x, y in ((box[0], box[1]), (box[0], box[3]), (box[2], box[1]), (box[2], box[3])):
            p_C = X_CW @ np.array([x, y, z])
            if p_C[2] <= 0:
                return False
            u, v = camera.fx * p_C[0] / p_C[2] + cx, camera.fy * p_C[1] / p_C[2] + cy
            if not (VIEW_MARGIN <= u <= camera.width - VIEW_MARGIN and VIEW_MARGIN <= v <= camera.height - VIEW_MARGIN):
                return False
    return True
