"""The scenario's schema: everything that defines one simulated world, as the dataclasses Drake's yaml_load_typed
fills from a scenario file.

A scenario names its task, the seed, the plant's time step and contact settings, the table, the task's scene, the
tools on the table (their shapes come from tool-set files, their placements from the scenario), the two cameras and
the light. The task's scene: for `tube` (the default), the tube and the cube in it; for `reach`, the reach zone
drawn on the table, the cube beyond its far edge, out of the arm's reach, and the low wall block against one of
the cube's sides. diagrams/scenario_checks.py checks one as a whole, diagrams/scenario_loading.py reads it
from its file; both fail with a `ScenarioError` that names the field and the value, before anything is built.
"""

import dataclasses as dc
import importlib.resources
from pathlib import Path

from pydrake.common.schema import Rotation, Transform
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.systems.sensors import CameraConfig

from systems.baxter_names import WRIST_CAMERA_FRAME

MODELS_DIR = Path(importlib.resources.files("tooluse.models"))  # models/, installed as package data
PACKAGE_NAME = "tooluse"
RENDERER = "vtk"  # the cameras' render engine: Drake's VTK, headless
TASKS = ("tube", "reach")  # the cube out of the tube; the cube brought within reach


class ScenarioError(ValueError):
    """A scenario that cannot be built; the message names the field and the value."""


@dc.dataclass
class HookShape:
    """A hook on a tool's handle: `length` is how far it sticks out sideways from the handle's edge (at most
    0.15 m), `width` its extent along the handle; `side` is left, right or both. Where it is along the handle:
    `at`, the distance of its centre from the handle's back end, or `end`, a shorthand: back or front (flush with
    that end) or middle (centred). Neither: back."""

    length: float = 0.05
    width: float = 0.02
    end: str | None = None
    side: str = "left"
    at: float | None = None


@dc.dataclass
class ToolShape:
    """A tool: a handle (length along the tool's x, width across it) and hooks, all `thickness` tall."""

    handle_length: float = 0.30
    handle_width: float = 0.02
    thickness: float = 0.015
    hooks: list[HookShape] = dc.field(default_factory=list)
    mass: float = 0.08


@dc.dataclass
class ToolSet:
    """A file of named tool shapes (models/tools/*.yaml)."""

    tools: dict[str, ToolShape] = dc.field(default_factory=dict)


@dc.dataclass
class ToolPlacement:
    """One tool on the table: `shape` names a tool in the scenario's tool sets; (x, y) is the centre of its
    handle in the world and `yaw_deg` the direction of its handle's back end (degrees counter-clockwise from W's
    x, -180..180); `color` is its RGBA, which says nothing about its type."""

    name: str = ""
    shape: str = ""
    x: float = 0.5
    y: float = -0.4
    color: list[float] = dc.field(default_factory=lambda: [0.16, 0.42, 0.24, 1.0])
    yaw_deg: float = 0.0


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
    """The narrow channel: a floor plate, two side walls and a back wall, open at one end (the mouth) and on
    top. (mouth_x, center_y) is the middle of the mouth and `yaw_deg` the direction of the tube's axis from the
    mouth into it (degrees counter-clockwise from W's x, -180..180; 0: the mouth faces the robot). inner_length
    and inner_width are the free floor inside."""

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
    yaw_deg: float = 0.0


@dc.dataclass
class Cube:
    """The cube. In the tube task, in the tube against its `side` inner wall (left or right), its front face
    `depth` metres behind the mouth, both in the tube's frame. In the reach task, on the zone's axis beyond its far
    edge, its near face `depth` metres from that edge, the wall against its `side` face (left = +y of the zone's
    frame), its faces square to the zone's."""

    side: str = "left"
    depth: float = 0.08
    size: float = 0.05
    mass: float = 0.1
    color: list[float] = dc.field(default_factory=lambda: [0.85, 0.12, 0.10, 1.0])


@dc.dataclass
class Zone:
    """The reach zone, a rectangle drawn on the table (nothing to collide with: the cube slides over it):
    (x, y) is its centre, `yaw_deg` the direction from it towards where the cube lies (degrees counter-clockwise
    from W's x, -180..180), `length` its extent along that direction and `width` across it; `color` its RGBA, a
    grey level apart from the table's so that its edges show (it says nothing of its type)."""

    x: float = 0.71
    y: float = -0.09
    yaw_deg: float = 15.0
    length: float = 0.14
    width: float = 0.20
    color: list[float] = dc.field(default_factory=lambda: [0.97, 0.97, 0.95, 1.0])


@dc.dataclass
class Wall:
    """The low block standing against the cube's `cube.side` face in the reach task, its far end flush with the
    cube's far face: `length` along the zone's direction, `width` across it, `height` below the cube's top (so
    the camera sees the cube's top whole). Heavy, so that a tool dragged past it does not move it. `color` is its
    RGBA, a grey level apart from the cube's so that the edge between their top faces shows."""

    length: float = 0.08
    width: float = 0.03
    height: float = 0.03
    mass: float = 2.0
    color: list[float] = dc.field(default_factory=lambda: [0.60, 0.62, 0.66, 1.0])


def wrist_camera_config() -> CameraConfig:
    """The right hand camera (Baxter's 640x400 mode), on the right_hand_camera frame."""
    return CameraConfig(name="wrist_camera", width=640, height=400, focal=CameraConfig.FocalLength(x=403.0, y=403.0),
                        fps=10.0, clipping_near=0.02, clipping_far=5.0, z_near=0.0202, z_far=4.95,
                        renderer_name=RENDERER, X_PB=Transform(base_frame=WRIST_CAMERA_FRAME))


def global_camera_config() -> CameraConfig:
    """The camera above the table, looking straight down."""
    rotation = Rotation()
    rotation.set_rpy_deg([180.0, 0.0, -90.0])
    return CameraConfig(name="global_camera", width=800, height=600,
                        focal=CameraConfig.FocalLength(x=930.0, y=930.0), fps=2.0, clipping_near=0.02,
                        clipping_far=5.0, z_near=0.0202, z_far=4.95, renderer_name=RENDERER,
                        X_PB=Transform(translation=[0.65, -0.45, 1.10], rotation=rotation))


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
    """One simulated world (see the module's doc). The task's scene is `tube` and `cube` for the tube task,
    `zone`, `cube` and `wall` for the reach task; the other task's fields are None (LoadScenario sets a reach
    task's `zone` and `wall` to their defaults where the file does not give them)."""

    task: str = "tube"
    seed: int = 0
    plant_config: MultibodyPlantConfig = dc.field(default_factory=lambda: MultibodyPlantConfig(
        time_step=0.005, discrete_contact_approximation="sap", contact_model="hydroelastic_with_fallback"))
    table: Table = dc.field(default_factory=Table)
    tube: Tube | None = dc.field(default_factory=Tube)
    cube: Cube = dc.field(default_factory=Cube)
    zone: Zone | None = None
    wall: Wall | None = None
    tool_sets: list[str] = dc.field(default_factory=list)
    tools: list[ToolPlacement] = dc.field(default_factory=list)
    teacher_tool: str = ""
    # Home: the right arm hangs beside the table, out of the global camera's view.
    right_arm_posture: list[float] = dc.field(default_factory=lambda: [-0.8, -0.6, 0.0, 1.6, 0.0, 0.6, 0.0])
    left_arm_posture: list[float] = dc.field(default_factory=lambda: [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0])
    gripper_opening: float = 0.0
    controller: Controller = dc.field(default_factory=Controller)
    # Drake's CameraConfig: intrinsics, clipping, the pose X_PB on its base frame (the wrist camera's is the hand's
    # camera frame, the global camera's the world), and `fps`, how often perception looks through it.
    wrist_camera: CameraConfig = dc.field(default_factory=wrist_camera_config)
    global_camera: CameraConfig = dc.field(default_factory=global_camera_config)
    light: Light = dc.field(default_factory=Light)

    # Resolved at load: the shape of every placed tool, by tool name.
    shapes: dict[str, ToolShape] = dc.field(default_factory=dict)
