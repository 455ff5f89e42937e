"""The scenario: everything that defines one simulated world, loaded from YAML with Drake's yaml_load_typed.

A scenario names the seed, the plant's time step and contact settings, the table, the tube and the cube in it,
the tools on the table (their shapes come from tool-set files, their placements from the scenario), the two
cameras and the light. `load_scenario` checks it as a whole and fails with a `ScenarioError` that names the
field and the value, before anything is built.
"""


import dataclasses as dc
import math
import typing
from pathlib import Path

from pydrake.common.yaml import yaml_load_data, yaml_load_typed
from pydrake.multibody.plant import MultibodyPlantConfig

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
PACKAGE_NAME = "tooluse"


class ScenarioError(ValueError):
    """A scenario that cannot be built; the message names the field and the value."""


class ToolChoiceError(ScenarioError):
    """A tool to use that names no tool of the scenario and no tool perception sees."""


@dc.dataclass
class Hook:
    """A hook on a tool's handle: `length` is how far it sticks out sideways from the handle's edge, `width`
    its extent along the handle; `end` is back, front or middle; `side` is left, right or both."""

    length: float = 0.05
    width: float = 0.02
    end: str = "back"
    side: str = "left"


@dc.dataclass
class ToolShape:
    """A tool: a handle (length along the tool's x, width across it) and hooks, all `thickness` tall."""

    handle_length: float = 0.30
    handle_width: float = 0.02
    thickness: float = 0.015
    hooks: list[Hook] = dc.field(default_factory=list)
    mass: float = 0.08


@dc.dataclass
class ToolSet:
    """A file of named tool shapes (models/tools/*.yaml)."""

    tools: dict[str, ToolShape] = dc.field(default_factory=dict)


@dc.dataclass
class ToolPlacement:
    """One tool on the table: `shape` names a tool in the scenario's tool sets; (x, y) is the centre of its
    handle in the world; `color` is its RGBA, which says nothing about its type."""

    name: str = ""
    shape: str = ""
    x: float = 0.5
    y: float = -0.4
    color: list[float] = dc.field(default_factory=lambda: [0.16, 0.42, 0.24, 1.0])


@dc.dataclass
class Table:
    """The table: a slab standing on the floor with its top at z = top_z; x/y give its extent in the world."""

    top_z: float = -0.18
    x_min: float = 0.30
    x_max: float = 1.00
    y_min: float = -1.00
    y_max: float = 0.20
    color: list[float] = dc.field(default_factory=lambda: [0.80, 0.74, 0.62, 1.0])


@dc.dataclass
class Tube:
    """The narrow channel: a floor plate, two side walls and a back wall, open at the end facing the robot
    (the mouth, at x = mouth_x) and open on top. inner_length and inner_width are the free floor inside."""

    mouth_x: float = 0.60
    center_y: float = -0.12
    inner_length: float = 0.25
    inner_width: float = 0.12
    wall_thickness: float = 0.012
    wall_height: float = 0.06
    floor_thickness: float = 0.006
    mass: float = 2.0
    wall_color: list[float] = dc.field(default_factory=lambda: [0.13, 0.22, 0.45, 1.0])
    floor_color: list[float] = dc.field(default_factory=lambda: [0.93, 0.93, 0.90, 1.0])


@dc.dataclass
class Cube:
    """The cube in the tube, against its `side` inner wall (left or right), its front face `depth` metres
    behind the mouth."""

    side: str = "left"
    depth: float = 0.08
    size: float = 0.05
    mass: float = 0.1
    color: list[float] = dc.field(default_factory=lambda: [0.85, 0.12, 0.10, 1.0])


@dc.dataclass
class Camera:
    """A pinhole RgbdSensor. The wrist camera rides on the right hand camera frame (`parent_frame`); the
    global camera is fixed in the world at `xyz`/`rpy_deg` (X_WC, with the camera's z axis its optical axis).
    `rate` is how often perception asks it for an image (Hz)."""

    width: int = 640
    height: int = 480
    fx: float = 500.0
    fy: float = 500.0
    cx: float = -1.0
    cy: float = -1.0
    rate: float = 10.0
    near: float = 0.02
    far: float = 5.0
    parent_frame: str = ""
    xyz: list[float] = dc.field(default_factory=lambda: [0.0, 0.0, 0.0])
    rpy_deg: list[float] = dc.field(default_factory=lambda: [0.0, 0.0, 0.0])

    def center(self) -> tuple[float, float]:
        """The principal point; -1 means the image centre."""
        cx = self.cx if self.cx >= 0 else (self.width - 1) / 2
        cy = self.cy if self.cy >= 0 else (self.height - 1) / 2
        return cx, cy


@dc.dataclass
class Light:
    """The scene's light: a directional light shining straight down and a dim fill light from each camera,
    sharing `intensity` (1 is the default scene, lower is dimmer) in the ratio 1 - fill : fill."""

    intensity: float = 1.0
    fill: float = 0.25


@dc.dataclass
class Controller:
    """Plant-level PD gains of the joint actuators (arm joints, then fingers)."""

    arm_kp: list[float] = dc.field(default_factory=lambda: [1500.0, 3000.0, 800.0, 800.0, 200.0, 200.0, 100.0])
    arm_kd: list[float] = dc.field(default_factory=lambda: [60.0, 120.0, 30.0, 30.0, 6.0, 6.0, 3.0])
    finger_kp: float = 2000.0
    finger_kd: float = 20.0


@dc.dataclass
class Scenario:
    seed: int = 0
    plant_config: MultibodyPlantConfig = dc.field(default_factory=lambda: MultibodyPlantConfig(
        time_step=0.005, discrete_contact_approximation="sap", contact_model="hydroelastic_with_fallback"))
    table: Table = dc.field(default_factory=Table)
    tube: Tube = dc.field(default_factory=Tube)
    cube: Cube = dc.field(default_factory=Cube)
    tool_sets: list[str] = dc.field(default_factory=list)
    tools: list[ToolPlacement] = dc.field(default_factory=list)
    teacher_tool: str = ""
    # Home: the right arm hangs beside the table, out of the global camera's view.
    right_arm_posture: list[float] = dc.field(default_factory=lambda: [-0.8, -0.6, 0.0, 1.6, 0.0, 0.6, 0.0])
    left_arm_posture: list[float] = dc.field(default_factory=lambda: [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0])
    gripper_opening: float = 0.0
    controller: Controller = dc.field(default_factory=Controller)
    wrist_camera: Camera = dc.field(default_factory=lambda: Camera(
        width=640, height=400, fx=403.0, fy=403.0, rate=10.0, parent_frame="right_hand_camera"))
    global_camera: Camera = dc.field(default_factory=lambda: Camera(
        width=800, height=600, fx=930.0, fy=930.0, rate=2.0, xyz=[0.65, -0.45, 1.10], rpy_deg=[180.0, 0.0, -90.0]))
    light: Light = dc.field(default_factory=Light)

    # Resolved at load: the shape of every placed tool, by tool name.
    shapes: dict[str, ToolShape] = dc.field(default_factory=dict)


SIDES = ("left", "right")
HOOK_ENDS = ("back", "front", "middle")
HOOK_SIDES = ("left", "right", "both")
CONTACT_APPROXIMATIONS = ("sap", "lagged", "similar", "tamsi")


def resolve_path(uri_or_path: str, relative_to: Path) -> Path:
    """package://tooluse/... is models/...; anything else is a path relative to the scenario file."""
    prefix = f"package://{PACKAGE_NAME}/"
    if uri_or_path.startswith(prefix):
        return MODELS_DIR / uri_or_path[len(prefix):]
    path = Path(uri_or_path)
    return path if path.is_absolute() else relative_to / path


def load_scenario(filename: str | Path, overrides: dict | None = None) -> Scenario:
    """Reads, resolves and checks a scenario file. Every problem is a ScenarioError naming field and value."""
    path = Path(filename)
    if not path.is_file():
        raise ScenarioError(f"scenario file {str(path)!r} does not exist")
    scenario = _yaml_load(path, Scenario)
    for key, value in (overrides or {}).items():
        setattr(scenario, key, value)
    scenario.shapes = _resolve_tool_shapes(scenario, path.parent)
    check_scenario(scenario)
    return scenario


def _yaml_load(path: Path, schema):
    """Checks the raw YAML against the schema first, so that a wrong key or value is reported by its field
    path (for example `cube.depth`), then lets Drake's yaml_load_typed build the dataclass."""
    try:
        raw = yaml_load_data(path.read_text())
    except RuntimeError as error:
        raise ScenarioError(f"{path}: not valid YAML: {str(error).splitlines()[0]}") from None
    if raw is None:
        raw = {}
    _check_yaml_value(raw, schema, "", path)
    try:
        return yaml_load_typed(filename=str(path), schema=schema)
    except (RuntimeError, ValueError, TypeError, AssertionError) as error:
        raise ScenarioError(f"{path}: {str(error).strip().splitlines()[0]}") from None


def _schema_fields(schema) -> dict | None:
    if dc.is_dataclass(schema):
        return {f.name: f.type for f in dc.fields(schema)}
    if hasattr(schema, "__fields__"):  # a pydrake-bound struct such as MultibodyPlantConfig
        return {f.name: f.type for f in schema.__fields__}
    return None


def _check_yaml_value(value, schema, field: str, path: Path) -> None:
    where = field or "the top level"
    fields = _schema_fields(schema)
    if fields is not None:
        if not isinstance(value, dict):
            raise ScenarioError(f"{path}: {where} must be a mapping of fields, got {value!r}")
        for key, item in value.items():
            if key not in fields or key == "shapes":
                known = sorted(k for k in fields if k != "shapes")
                raise ScenarioError(f"{path}: unknown field {_join(field, key)!r} (known fields: {known})")
            _check_yaml_value(item, fields[key], _join(field, key), path)
        return
    origin, args = typing.get_origin(schema), typing.get_args(schema)
    if origin is list:
        if not isinstance(value, list):
            raise ScenarioError(f"{path}: {where} must be a list, got {value!r}")
        for index, item in enumerate(value):
            _check_yaml_value(item, args[0], f"{field}[{index}]", path)
    elif origin is dict:
        if not isinstance(value, dict):
            raise ScenarioError(f"{path}: {where} must be a mapping, got {value!r}")
        for key, item in value.items():
            _check_yaml_value(item, args[1], _join(field, str(key)), path)
    elif schema is float and not (isinstance(value, int | float) and not isinstance(value, bool)):
        raise ScenarioError(f"{path}: {where} must be a number, got {value!r}")
    elif schema is int and not (isinstance(value, int) and not isinstance(value, bool)):
        raise ScenarioError(f"{path}: {where} must be an integer, got {value!r}")
    elif schema is bool and not isinstance(value, bool):
        raise ScenarioError(f"{path}: {where} must be true or false, got {value!r}")
    elif schema is str and not isinstance(value, str):
        raise ScenarioError(f"{path}: {where} must be a string, got {value!r}")


def _join(field: str, key: str) -> str:
    return f"{field}.{key}" if field else key


def _resolve_tool_shapes(scenario: Scenario, base: Path) -> dict[str, ToolShape]:
    library: dict[str, ToolShape] = {}
    for index, entry in enumerate(scenario.tool_sets):
        path = resolve_path(entry, base)
        if not path.is_file():
            raise ScenarioError(f"tool_sets[{index}]: file {entry!r} does not exist")
        library.update(_yaml_load(path, ToolSet).tools)
    shapes = {}
    for index, placement in enumerate(scenario.tools):
        if placement.shape not in library:
            raise ScenarioError(f"tools[{index}].shape: {placement.shape!r} is not in the tool sets "
                                f"(known: {sorted(library)})")
        shapes[placement.name] = library[placement.shape]
    return shapes


def _positive(field: str, value: float) -> None:
    if not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
        raise ScenarioError(f"{field} must be a positive number, got {value!r}")


def _one_of(field: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise ScenarioError(f"{field} must be one of {list(allowed)}, got {value!r}")


def _color(field: str, rgba: list[float]) -> None:
    if len(rgba) != 4 or not all(0.0 <= c <= 1.0 for c in rgba):
        raise ScenarioError(f"{field} must be four numbers in [0, 1] (RGBA), got {rgba!r}")


def check_scenario(s: Scenario) -> None:
    if not isinstance(s.seed, int) or s.seed < 0:
        raise ScenarioError(f"seed must be a non-negative integer, got {s.seed!r}")
    _positive("plant_config.time_step", s.plant_config.time_step)
    _one_of("plant_config.discrete_contact_approximation", s.plant_config.discrete_contact_approximation,
            CONTACT_APPROXIMATIONS)
    _check_table(s.table)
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


GRIPPER_MAX_OPENING = 2 * 0.020833  # total finger stroke [baxter_kinematics.md 7.2]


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


def _check_tools(s: Scenario) -> None:
    names = [p.name for p in s.tools]
    for index, placement in enumerate(s.tools):
        if not placement.name.isidentifier():
            raise ScenarioError(f"tools[{index}].name must be an identifier, got {placement.name!r}")
        if names.count(placement.name) > 1:
            raise ScenarioError(f"tools[{index}].name {placement.name!r} is used twice")
        _color(f"tools[{index}].color", placement.color)
        shape = s.shapes[placement.name]
        label = f"tool {placement.shape!r} (tools[{index}])"
        for field in ("handle_length", "handle_width", "thickness", "mass"):
            _positive(f"{label}.{field}", getattr(shape, field))
        if shape.handle_width > 0.8 * GRIPPER_MAX_OPENING:
            raise ScenarioError(f"{label}.handle_width {shape.handle_width!r} is too wide for the gripper "
                                f"(opens {GRIPPER_MAX_OPENING:.4f} m)")
        for k, hook in enumerate(shape.hooks):
            _positive(f"{label}.hooks[{k}].length", hook.length)
            _positive(f"{label}.hooks[{k}].width", hook.width)
            _one_of(f"{label}.hooks[{k}].end", hook.end, HOOK_ENDS)
            _one_of(f"{label}.hooks[{k}].side", hook.side, HOOK_SIDES)
            if hook.width > shape.handle_length / 2:
                raise ScenarioError(f"{label}.hooks[{k}].width {hook.width!r} is more than half the handle")
    footprints = [("tube", tube_footprint(s.tube))]
    footprints += [(f"tools[{i}] ({p.name})", tool_footprint(p, s.shapes[p.name])) for i, p in enumerate(s.tools)]
    t = s.table
    for label, (x0, y0, x1, y1) in footprints:
        if x0 < t.x_min or x1 > t.x_max or y0 < t.y_min or y1 > t.y_max:
            raise ScenarioError(f"{label} at x {x0:.3f}..{x1:.3f}, y {y0:.3f}..{y1:.3f} is not on the table")
    for i, (label_a, a) in enumerate(footprints):
        for label_b, b in footprints[i + 1:]:
            if _overlap(a, b):
                raise ScenarioError(f"{label_b} is placed on top of {label_a}: their footprints overlap "
                                    f"({_fmt_box(b)} and {_fmt_box(a)})")


def _overlap(a, b, gap: float = 0.01) -> bool:
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def _fmt_box(b) -> str:
    return f"x {b[0]:.3f}..{b[2]:.3f}, y {b[1]:.3f}..{b[3]:.3f}"


def _check_camera(name: str, c: Camera) -> None:
    for field in ("width", "height"):
        value = getattr(c, field)
        if not isinstance(value, int) or value <= 0:
            raise ScenarioError(f"{name}.{field} must be a positive integer, got {value!r}")
    for field in ("fx", "fy", "rate", "near", "far"):
        _positive(f"{name}.{field}", getattr(c, field))
    if c.near >= c.far:
        raise ScenarioError(f"{name}.near {c.near!r} must be below {name}.far {c.far!r}")
    if len(c.xyz) != 3 or len(c.rpy_deg) != 3:
        raise ScenarioError(f"{name}.xyz and {name}.rpy_deg need three numbers each, got {c.xyz!r}, {c.rpy_deg!r}")


# Geometry shared by the checks, the models and the tests: footprints are (x_min, y_min, x_max, y_max) in W.

def tube_footprint(tube: Tube) -> tuple[float, float, float, float]:
    half = tube.inner_width / 2 + tube.wall_thickness
    return (tube.mouth_x, tube.center_y - half,
            tube.mouth_x + tube.inner_length + tube.wall_thickness, tube.center_y + half)


def tube_inner(tube: Tube) -> tuple[float, float, float, float]:
    half = tube.inner_width / 2
    return (tube.mouth_x, tube.center_y - half, tube.mouth_x + tube.inner_length, tube.center_y + half)


def cube_center(tube: Tube, cube: Cube) -> tuple[float, float]:
    """The cube's centre in the table plane, against the `side` inner wall at `depth` from the mouth."""
    x = tube.mouth_x + cube.depth + cube.size / 2
    offset = tube.inner_width / 2 - cube.size / 2
    return x, tube.center_y + (offset if cube.side == "left" else -offset)


def tool_parts(shape: ToolShape) -> list[tuple[str, tuple[float, float, float, float]]]:
    """The tool's boxes in its own frame T (handle centre at the origin, x along the handle): the handle,
    then one box per hook and side, as (name, (x_min, y_min, x_max, y_max))."""
    half_l, half_w = shape.handle_length / 2, shape.handle_width / 2
    parts = [("handle", (-half_l, -half_w, half_l, half_w))]
    for k, hook in enumerate(shape.hooks):
        if hook.end == "back":
            x0 = half_l - hook.width
        elif hook.end == "front":
            x0 = -half_l
        else:
            x0 = -hook.width / 2
        sides = ("left", "right") if hook.side == "both" else (hook.side,)
        for side in sides:
            y0, y1 = (half_w, half_w + hook.length) if side == "left" else (-half_w - hook.length, -half_w)
            parts.append((f"hook{k}_{side}", (x0, y0, x0 + hook.width, y1)))
    return parts


def tool_footprint(placement: ToolPlacement, shape: ToolShape) -> tuple[float, float, float, float]:
    boxes = [box for _, box in tool_parts(shape)]
    return (placement.x + min(b[0] for b in boxes), placement.y + min(b[1] for b in boxes),
            placement.x + max(b[2] for b in boxes), placement.y + max(b[3] for b in boxes))
