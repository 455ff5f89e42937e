"""The checks of a scenario as a whole, before anything is built: its task and the task's scene (the cube inside
the tube; or the zone drawn apart from the table's grey, the wall low against the cube), sizes, angles, colours,
the hooks on their handles, the objects on the table and apart (their footprints as they lie, rotated), the
cameras. Each failure is a ScenarioError that names the field and the value.

The world may hold what the robot cannot use: a handle wider than the gripper opens is a valid tool.
"""

import math

from pydrake.systems.sensors import CameraConfig

from diagrams.scenario import TASKS, Cube, Scenario, ScenarioError, Table, ToolShape, Tube, Wall, Zone
from diagrams.scene_geometry import (
    footprint_box,
    footprints_distance,
    hook_center_x,
    hook_sides,
    on_table,
    task_footprints,
    tool_boxes,
)
from systems.baxter_names import GRIPPER_MAX_OPENING
from systems.messages import HOOK_ENDS, SIDES

HOOK_SIDES = (*SIDES, "both")  # a scenario's hook may stick out to both sides at once (a T)
MAX_HOOK_LENGTH = 0.15
OBJECT_GAP = 0.01  # footprints closer than this are on top of each other
CONTACT_APPROXIMATIONS = ("sap", "lagged", "similar", "tamsi")
# The zone is a drawing: only its grey level against the table's shows its edges; the wall's top face meets the
# cube's with no shaded side between them where the camera looks over the cube. Both need this step of grey.
MIN_GREY_STEP = 0.2
TOUCHING = {frozenset(("cube", "wall"))}  # footprints that stand against each other by design


def _positive(field: str, value: float) -> None:
    if not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
        raise ScenarioError(f"{field} must be a positive number, got {value!r}")


def _one_of(field: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise ScenarioError(f"{field} must be one of {list(allowed)}, got {value!r}")


def _angle(field: str, value: float) -> None:
    if not isinstance(value, int | float) or isinstance(value, bool) or not -180.0 <= value <= 180.0:
        raise ScenarioError(f"{field} must be an angle in degrees from -180 to 180, got {value!r}")


def _color(field: str, rgba: list[float]) -> None:
    if len(rgba) != 4 or not all(0.0 <= c <= 1.0 for c in rgba):
        raise ScenarioError(f"{field} must be four numbers in [0, 1] (RGBA), got {rgba!r}")


def _grey(rgba: list[float]) -> float:
    """The grey level of a colour, as the detector's conversion weighs it."""
    return 0.299 * rgba[0] + 0.587 * rgba[1] + 0.114 * rgba[2]


def check_scenario(s: Scenario) -> None:
    _check_task(s)
    if not isinstance(s.seed, int) or s.seed < 0:
        raise ScenarioError(f"seed must be a non-negative integer, got {s.seed!r}")
    _positive("plant_config.time_step", s.plant_config.time_step)
    _one_of("plant_config.discrete_contact_approximation", s.plant_config.discrete_contact_approximation,
            CONTACT_APPROXIMATIONS)
    _check_table(s.table)
    if s.task == "reach":
        _check_reach_scene(s.zone, s.cube, s.wall, s.table)
    else:
        _check_tube_and_cube(s.tube, s.cube)
    _check_tools(s)
    for name in ("wrist_camera", "global_camera"):
        _check_camera(name, getattr(s, name))
    _positive("light.intensity", s.light.intensity)
    if not 0.0 <= s.light.fill <= 1.0:
        raise ScenarioError(f"light.fill must be in [0, 1], got {s.light.fill!r}")
    for field in ("right_arm_posture", "left_arm_posture"):
        if len(getattr(s, field)) != 7:
            raise ScenarioError(f"{field} must list 7 joint angles, got {getattr(s, field)!r}")
    if not 0.0 <= s.gripper_opening <= GRIPPER_MAX_OPENING:
        raise ScenarioError(f"gripper_opening must be in [0, {GRIPPER_MAX_OPENING}], got {s.gripper_opening!r}")
    if s.teacher_tool and s.teacher_tool not in s.shapes:
        raise ScenarioError(f"teacher_tool: {s.teacher_tool!r} is not one of the tools {sorted(s.shapes)}")


def _check_task(s: Scenario) -> None:
    """The task is known, and the scenario has its scene's fields and not the other task's."""
    _one_of("task", s.task, TASKS)
    fields = {"tube": s.tube, "zone": s.zone, "wall": s.wall}
    needed = ("zone", "wall") if s.task == "reach" else ("tube",)
    for field, value in fields.items():
        if field in needed and value is None:
            raise ScenarioError(f"{field} is missing: the {s.task} task needs it")
        if field not in needed and value is not None:
            raise ScenarioError(f"{field} is no field of the {s.task} task (task: {s.task})")


def _check_table(t: Table) -> None:
    if not (t.x_min < t.x_max):
        raise ScenarioError(f"table.x_min must be below table.x_max, got {t.x_min!r} and {t.x_max!r}")
    if not (t.y_min < t.y_max):
        raise ScenarioError(f"table.y_min must be below table.y_max, got {t.y_min!r} and {t.y_max!r}")
    if not -0.9 < t.top_z < 0.5:
        raise ScenarioError(f"table.top_z must be between the floor (-0.9242) and 0.5, got {t.top_z!r}")
    _color("table.color", t.color)


def _check_tube_and_cube(tube: Tube, cube: Cube) -> None:
    for field in ("inner_length", "inner_width", "wall_thickness", "wall_height", "floor_thickness", "mass"):
        _positive(f"tube.{field}", getattr(tube, field))
    _angle("tube.yaw_deg", tube.yaw_deg)
    for field in ("depth", "size", "mass"):
        if field == "depth" and cube.depth == 0:
            continue
        _positive(f"cube.{field}", getattr(cube, field))
    _one_of("cube.side", cube.side, SIDES)
    _color("tube.wall_color", tube.wall_color)
    _color("tube.floor_color", tube.floor_color)
    _color("cube.color", cube.color)
    if cube.size >= tube.inner_width:
        raise ScenarioError(f"cube.size {cube.size!r} does not fit inside the tube (tube.inner_width "
                            f"{tube.inner_width!r}): the cube would be outside the tube")
    if cube.depth + cube.size > tube.inner_length:
        raise ScenarioError(f"cube.depth {cube.depth!r} puts the cube outside the tube: depth + size "
                            f"({cube.depth + cube.size:.3f}) exceeds tube.inner_length {tube.inner_length!r}")
    if cube.size > tube.wall_height + tube.floor_thickness + 0.05:
        raise ScenarioError(f"cube.size {cube.size!r} sticks far out of the tube's walls "
                            f"(wall_height {tube.wall_height!r})")


def _check_reach_scene(zone: Zone, cube: Cube, wall: Wall, table: Table) -> None:
    for field in ("length", "width"):
        _positive(f"zone.{field}", getattr(zone, field))
    _angle("zone.yaw_deg", zone.yaw_deg)
    _color("zone.color", zone.color)
    if abs(_grey(zone.color) - _grey(table.color)) < MIN_GREY_STEP:
        raise ScenarioError(f"zone.color {zone.color!r} has the table's grey level (grey {_grey(zone.color):.2f} "
                            f"against {_grey(table.color):.2f}; they must differ by {MIN_GREY_STEP}): its edges "
                            f"would not show")
    for field in ("size", "mass"):
        _positive(f"cube.{field}", getattr(cube, field))
    if not isinstance(cube.depth, int | float) or not math.isfinite(cube.depth) or cube.depth < 0:
        raise ScenarioError(f"cube.depth must be a number, 0 or more (from the zone's far edge), got {cube.depth!r}")
    _one_of("cube.side", cube.side, SIDES)
    _color("cube.color", cube.color)
    for field in ("length", "width", "height", "mass"):
        _positive(f"wall.{field}", getattr(wall, field))
    _color("wall.color", wall.color)
    if abs(_grey(wall.color) - _grey(cube.color)) < MIN_GREY_STEP:
        raise ScenarioError(f"wall.color {wall.color!r} is too near the cube's grey level (grey "
                            f"{_grey(wall.color):.2f} against {_grey(cube.color):.2f}; they must differ by "
                            f"{MIN_GREY_STEP}): the edge between their tops would not show")
    if wall.height >= cube.size:
        raise ScenarioError(f"wall.height {wall.height!r} is not below the cube's top (cube.size {cube.size!r}): "
                            f"the wall is a low block")


def _check_tools(s: Scenario) -> None:
    names = [p.name for p in s.tools]
    for index, placement in enumerate(s.tools):
        if not placement.name.isidentifier():
            raise ScenarioError(f"tools[{index}].name must be an identifier, got {placement.name!r}")
        if names.count(placement.name) > 1:
            raise ScenarioError(f"tools[{index}].name {placement.name!r} is used twice")
        _color(f"tools[{index}].color", placement.color)
        _angle(f"tools[{index}].yaw_deg", placement.yaw_deg)
        _check_shape(f"tool {placement.shape!r} (tools[{index}])", s.shapes[placement.name])
    footprints = task_footprints(s)
    footprints += [(f"tools[{i}] ({p.name})", tool_boxes(p, s.shapes[p.name])) for i, p in enumerate(s.tools)]
    for label, polygons in footprints:
        if not on_table(polygons, s.table):
            raise ScenarioError(f"{label} at {_fmt_extent(polygons)} is not on the table")
    for i, (label_a, a) in enumerate(footprints):
        for label_b, b in footprints[i + 1:]:
            if frozenset((label_a, label_b)) not in TOUCHING and footprints_distance(a, b) < OBJECT_GAP:
                raise ScenarioError(f"{label_b} is placed on top of {label_a}: their footprints (as they lie, "
                                    f"rotated) overlap or are closer than {OBJECT_GAP} m ({_fmt_extent(b)} and "
                                    f"{_fmt_extent(a)})")


def _check_shape(label: str, shape: ToolShape) -> None:
    """A handle with hooks that lie on it, apart from one another."""
    for field in ("handle_length", "handle_width", "thickness", "mass"):
        _positive(f"{label}.{field}", getattr(shape, field))
    spans = []
    for k, hook in enumerate(shape.hooks):
        field = f"{label}.hooks[{k}]"
        _positive(f"{field}.length", hook.length)
        _positive(f"{field}.width", hook.width)
        if hook.length > MAX_HOOK_LENGTH:
            raise ScenarioError(f"{field}.length {hook.length!r} is longer than a hook may be ({MAX_HOOK_LENGTH} m)")
        _one_of(f"{field}.side", hook.side, HOOK_SIDES)
        if hook.at is not None and hook.end is not None:
            raise ScenarioError(f"{field} gives both at ({hook.at!r}) and end ({hook.end!r}): give one")
        if hook.end is not None:
            _one_of(f"{field}.end", hook.end, HOOK_ENDS)
        if hook.width > shape.handle_length / 2:
            raise ScenarioError(f"{field}.width {hook.width!r} is more than half the handle")
        if hook.at is not None:
            if not isinstance(hook.at, int | float) or isinstance(hook.at, bool) or not math.isfinite(hook.at):
                raise ScenarioError(f"{field}.at must be a number, got {hook.at!r}")
            if not hook.width / 2 <= hook.at <= shape.handle_length - hook.width / 2:
                raise ScenarioError(
                    f"{field}.at {hook.at!r} puts the hook off the handle: its centre must be "
                    f"{hook.width / 2:.4g} to {shape.handle_length - hook.width / 2:.4g} m from the handle's back "
                    f"end (handle_length {shape.handle_length!r}, width {hook.width!r})")
        center = hook_center_x(shape, hook)
        for side in hook_sides(hook):
            for j, (other_side, low, high) in spans:
                if other_side == side and low < center + hook.width / 2 and center - hook.width / 2 < high:
                    raise ScenarioError(f"{field} overlaps {label}.hooks[{j}] on the {side} side of the handle")
            spans.append((k, (side, center - hook.width / 2, center + hook.width / 2)))


def _fmt_extent(polygons) -> str:
    x0, y0, x1, y1 = footprint_box(polygons)
    return f"x {x0:.3f}..{x1:.3f}, y {y0:.3f}..{y1:.3f}"


def _check_camera(name: str, c: CameraConfig) -> None:
    for field in ("width", "height"):
        value = getattr(c, field)
        if not isinstance(value, int) or value <= 0:
            raise ScenarioError(f"{name}.{field} must be a positive integer, got {value!r}")
    for field in ("focal_x", "focal_y"):
        _positive(f"{name}.focal", getattr(c, field)())
    for field in ("fps", "clipping_near", "clipping_far", "z_near", "z_far"):
        _positive(f"{name}.{field}", getattr(c, field))
    if c.clipping_near >= c.clipping_far:
        raise ScenarioError(f"{name}.clipping_near {c.clipping_near!r} must be below {name}.clipping_far "
                            f"{c.clipping_far!r}")
