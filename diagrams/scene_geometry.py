"""The scene's geometry as the scenario gives it: the frames of the tube, the reach zone, the wall, the cube and
the tools, their boxes in those frames, and their footprints in the world.

The arguments are the scenario's records (diagrams/scenario.py: Tube, Zone, Wall, Cube, ToolShape, HookShape,
ToolPlacement) or anything with the same fields. Boxes are (x_min, y_min, x_max, y_max) in the frame their owner
names; poses are Pose2 in W (docs/conventions.md): the tube's frame at the middle of its mouth with +x along its
axis into it, the zone's at its centre with +x towards where the cube lies, the wall's at its centre with its
axes the zone's, the cube's at its centre, a tool's at its handle's centre with +x along the handle to the end
the scenario calls its back.
"""

import math

import numpy as np

from systems.messages import Box2, Pose2, bounding_box, box_corners
from systems.polygons import convex_distance


def tube_pose(tube) -> Pose2:
    return Pose2(tube.mouth_x, tube.center_y, math.radians(tube.yaw_deg))


def tube_extent(tube) -> tuple[float, float, float, float]:
    """The tube's outer footprint in its own frame."""
    half = tube.inner_width / 2 + tube.wall_thickness
    return (0.0, -half, tube.inner_length + tube.wall_thickness, half)


def tube_free_space(tube) -> tuple[float, float, float, float]:
    """The tube's inner floor, between its walls, in its own frame."""
    half = tube.inner_width / 2
    return (0.0, -half, tube.inner_length, half)


def tube_footprint(tube) -> tuple[float, float, float, float]:
    """The axis-aligned box in W around the tube's outer footprint."""
    return world_box(tube_pose(tube), tube_extent(tube))


def tube_inner(tube) -> tuple[float, float, float, float]:
    """The axis-aligned box in W around the tube's inner floor."""
    return world_box(tube_pose(tube), tube_free_space(tube))


def cube_pose(tube, cube) -> Pose2:
    """The cube's centre in the table plane, against the `side` inner wall at `depth` from the mouth (both in the
    tube's frame), its faces square to the tube's."""
    offset = tube.inner_width / 2 - cube.size / 2
    p_TubeCube = Pose2(cube.depth + cube.size / 2, offset if cube.side == "left" else -offset)
    return tube_pose(tube).compose(p_TubeCube)


def zone_pose(zone) -> Pose2:
    return Pose2(zone.x, zone.y, math.radians(zone.yaw_deg))


def zone_extent(zone) -> tuple[float, float, float, float]:
    """The zone's rectangle in its own frame."""
    return (-zone.length / 2, -zone.width / 2, zone.length / 2, zone.width / 2)


def reach_cube_pose(zone, cube) -> Pose2:
    """The reach task's cube: on the zone's axis, its near face `depth` beyond the zone's far edge, its faces
    square to the zone's."""
    return zone_pose(zone).compose(Pose2(zone.length / 2 + cube.depth + cube.size / 2, 0.0))


def wall_pose(zone, cube, wall) -> Pose2:
    """The wall's centre, against the cube's `side` face (left: +y of the zone's frame), its far end flush with the
    cube's far face; its axes the zone's."""
    far = zone.length / 2 + cube.depth + cube.size
    across = cube.size / 2 + wall.width / 2
    return zone_pose(zone).compose(Pose2(far - wall.length / 2, across if cube.side == "left" else -across))


def wall_extent(wall) -> tuple[float, float, float, float]:
    return (-wall.length / 2, -wall.width / 2, wall.length / 2, wall.width / 2)


def cube_extent(cube) -> tuple[float, float, float, float]:
    half = cube.size / 2
    return (-half, -half, half, half)


def scene_cube_pose(scenario) -> Pose2:
    """The cube's centre in the table plane, as the scenario's task places it."""
    if scenario.task == "reach":
        return reach_cube_pose(scenario.zone, scenario.cube)
    return cube_pose(scenario.tube, scenario.cube)


def cube_base_height(scenario) -> float:
    """How high above the table the cube's base is: on the tube's floor plate, or on the table."""
    return 0.0 if scenario.task == "reach" else scenario.tube.floor_thickness


def task_footprints(scenario) -> list[tuple[str, list[np.ndarray]]]:
    """The footprints in W of the task's scene, each named: the tube's; or the zone's, the wall's and the
    cube's."""
    if scenario.task == "reach":
        zone, cube, wall = scenario.zone, scenario.cube, scenario.wall
        return [("zone", [world_corners(zone_pose(zone), zone_extent(zone))]),
                ("wall", [world_corners(wall_pose(zone, cube, wall), wall_extent(wall))]),
                ("cube", [world_corners(reach_cube_pose(zone, cube), cube_extent(cube))])]
    return [("tube", [tube_outline(scenario.tube)])]


def tool_pose(placement) -> Pose2:
    return Pose2(placement.x, placement.y, math.radians(placement.yaw_deg))


def hook_center_x(shape, hook) -> float:
    """Where a hook's centre is along the handle, in the tool's frame: `at` from the back end (+x), or where its
    `end` shorthand puts it: flush with the back end (also when it has neither), flush with the front end, or
    centred."""
    half = shape.handle_length / 2
    if hook.at is not None:
        return half - hook.at
    end = hook.end or "back"
    return {"back": half - hook.width / 2, "front": -half + hook.width / 2, "middle": 0.0}[end]


def hook_sides(hook) -> tuple[str, ...]:
    return ("left", "right") if hook.side == "both" else (hook.side,)


def tool_parts(shape) -> list[tuple[str, tuple[float, float, float, float]]]:
    """The tool's boxes in its own frame (handle centre at the origin, x along the handle): the handle, then one
    box per hook and side, as (name, (x_min, y_min, x_max, y_max)); hook k's on `side` is named hook{k}_{side}."""
    half_l, half_w = shape.handle_length / 2, shape.handle_width / 2
    parts = [("handle", (-half_l, -half_w, half_l, half_w))]
    for k, hook in enumerate(shape.hooks):
        x0 = hook_center_x(shape, hook) - hook.width / 2
        for side in hook_sides(hook):
            y0, y1 = (half_w, half_w + hook.length) if side == "left" else (-half_w - hook.length, -half_w)
            parts.append((f"hook{k}_{side}", (x0, y0, x0 + hook.width, y1)))
    return parts


def tool_extent(shape) -> tuple[float, float, float, float]:
    """The rectangle around the whole tool in its own frame."""
    boxes = np.array([box for _, box in tool_parts(shape)])
    return (float(boxes[:, 0].min()), float(boxes[:, 1].min()), float(boxes[:, 2].max()), float(boxes[:, 3].max()))


def world_corners(pose: Pose2, box) -> np.ndarray:
    """The four corners (4 x 2) in W of a box in the frame `pose`."""
    return pose.apply(box_corners(Box2(*box)))


def world_box(pose: Pose2, box) -> tuple[float, float, float, float]:
    b = bounding_box(world_corners(pose, box))
    return (b.x_min, b.y_min, b.x_max, b.y_max)


def tool_boxes(placement, shape) -> list[np.ndarray]:
    """The tool's boxes (handle and hooks) in W, each as its four corners: its footprint is their union."""
    pose = tool_pose(placement)
    return [world_corners(pose, box) for _, box in tool_parts(shape)]


def footprint_box(polygons: list[np.ndarray]) -> tuple[float, float, float, float]:
    """The axis-aligned box in W around a footprint (a union of polygons in the table plane)."""
    points = np.concatenate(polygons)
    (x0, y0), (x1, y1) = points.min(axis=0), points.max(axis=0)
    return (float(x0), float(y0), float(x1), float(y1))


def on_table(polygons: list[np.ndarray], table) -> bool:
    """Whether a footprint lies wholly on the table top."""
    x0, y0, x1, y1 = footprint_box(polygons)
    return table.x_min <= x0 and x1 <= table.x_max and table.y_min <= y0 and y1 <= table.y_max


def tube_outline(tube) -> np.ndarray:
    """The tube's outer footprint in W, as its four corners."""
    return world_corners(tube_pose(tube), tube_extent(tube))


def footprints_distance(a: list[np.ndarray], b: list[np.ndarray]) -> float:
    """The distance between two footprints, each a union of convex polygons."""
    return min(convex_distance(p, q) for p in a for q in b)
