"""Whether a tool has room at its place in a layout, in view and in reach: the one answer that the random layouts
(diagrams/experiments/randomize.py) and the printed tool's place (diagrams/experiments/design.py) both take.

A tool has room where
- its footprint (its handle and hooks as they lie, rotated) keeps its gap from each footprint already taken on the
  table, each with a gap of its own (the tube, the way into the tube's mouth, the reach task's pull way, the other
  tools): distances between the footprints as they lie;
- it lies in the global camera's view, from the table up to VIEW_HEIGHT (the tube's walls), VIEW_MARGIN pixels
  inside the image (the camera's own pinhole model, systems/perception/camera.py);
- the right arm can take it (ArmReach.graspable: the behaviours' grasp, planned as the IK controller plans it).
The scenario's own checks (diagrams/scenario_checks.py) ask only whether objects lie on the table and apart, with
the same footprints and distances.
"""

import numpy as np

from diagrams.experiments.reach import ArmReach
from diagrams.scenario import Cube, Scenario, Tube, Zone
from diagrams.scene_geometry import footprints_distance, tool_boxes, tube_extent, tube_pose, world_corners, zone_pose
from diagrams.system_config import camera_model, global_camera_pose
from systems.perception.camera import Projector

VIEW_MARGIN = 20  # pixels: every object is this far inside the global camera's image...
VIEW_HEIGHT = 0.07  # ...from the table up to this height (the tube's walls)
MOUTH_WAY_LENGTH = 1.0  # the way into the tube's mouth runs this far out of it, past the table's edge
# The reach task's pull way runs from this far behind the cube's far face (where the hook goes down) to this far
# nearer the robot than the zone's near edge (where the held tool's front end goes as the cube comes in).
PULL_WAY_BEHIND = 0.05
PULL_WAY_BEFORE = 0.10

# Footprints taken on the table, each a union of convex polygons, with the gap a tool keeps from it.
Taken = list[tuple[list[np.ndarray], float]]


def mouth_way(tube: Tube) -> np.ndarray:
    """The way the held tool goes into the tube: as wide as the tube, from its mouth MOUTH_WAY_LENGTH out, as
    four corners in W."""
    _, y0, _, y1 = tube_extent(tube)
    return world_corners(tube_pose(tube), (-MOUTH_WAY_LENGTH, y0, 0.0, y1))


def pull_way(zone: Zone, cube: Cube) -> np.ndarray:
    """The way the held tool takes in the reach task: as wide as the zone, from behind the cube to before the zone
    (the zone, the cube and the wall on it), as four corners in W."""
    half = zone.length / 2
    return world_corners(zone_pose(zone), (-half - PULL_WAY_BEFORE, -zone.width / 2,
                                           half + cube.depth + cube.size + PULL_WAY_BEHIND, zone.width / 2))


class ToolRoom:
    """The room for tools in layouts of a scenario (its global camera; `reach`: the arm's, or None when reach does
    not count)."""

    def __init__(self, scenario: Scenario, reach: ArmReach | None = None):
        self._projector = Projector(camera_model(scenario.global_camera), global_camera_pose(scenario.global_camera))
        self._heights = (scenario.table.top_z, scenario.table.top_z + VIEW_HEIGHT)
        self._reach = reach

    def in_view(self, polygons: list[np.ndarray]) -> bool:
        """Whether a footprint (polygons in the table plane) is in the global camera's image, VIEW_MARGIN pixels
        to spare, on the table and VIEW_HEIGHT above it."""
        corners = np.concatenate(polygons)
        return all(self._projector.sees(corners, z, VIEW_MARGIN) for z in self._heights)

    def has_room(self, layout: Scenario, index: int, taken: Taken) -> bool:
        """Whether the layout's tool number `index` has room where it lies (the module's doc), beside the
        footprints `taken`."""
        placement = layout.tools[index]
        footprint = tool_boxes(placement, layout.shapes[placement.name])
        return (self.in_view(footprint) and all(footprints_distance(footprint, other) >= gap for other, gap in taken)
                and (self._reach is None or self._reach.graspable(layout, index)))
