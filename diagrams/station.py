"""The Baxter station: plant, scene graph, cameras and drivers, built in a straight line from a Scenario.

Exported ports (Drake naming):
  inputs   right_arm.desired_state   [q(7), v(7)] of the right arm, rad and rad/s
           gripper.position_command  [opening] metres between the fingers (0 = closed; at most
                                     systems.baxter_names.GRIPPER_MAX_OPENING)
  outputs  baxter.state              Baxter's joint state [q(16), v(16)]: right arm, two fingers, left arm
                                     (systems.baxter_names.BAXTER_JOINTS)
           plant.state               the whole plant's state (robot and every free object)
           body_poses                every body's pose X_WB
           wrist_camera.rgb_image    ImageRgba8U from the right hand camera
           global_camera.rgb_image   ImageRgba8U from the camera above the table
           contact_results           the plant's contact results
The arms are driven by the plant's own PD-controlled actuators; Baxter's weight is compensated (gravity is off
for its bodies, as its own controller compensates it); the left arm holds the scenario's tucked posture. The
cameras are Drake's CameraConfig made into plain RgbdSensors, so an image is rendered only when a downstream
system asks for it (ApplyCameraConfig would add a sensor that renders and publishes at a fixed rate); they render
from a SceneGraph of their own, posed from the plant's state only then. Resting objects touch the table at their
boxes' corner points (point contact); hydroelastic contact everywhere else (the fingers on a handle, a hook on
the cube, the cube and the tool in the tube).
What the systems are told of the scenario is diagrams/system_config.py's.
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import (
    CollisionFilterDeclaration,
    GeometrySet,
    LightParameter,
    MakeRenderEngineVtk,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    RenderEngineVtkParams,
    Role,
    SceneGraph,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant
from pydrake.multibody.tree import JointActuatorIndex, PdControllerGains
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import AffineSystem, Multiplexer, Saturation
from pydrake.systems.rendering import MultibodyPositionToGeometryPose
from pydrake.systems.sensors import CameraConfig, RgbdSensor

from diagrams import scene_models
from diagrams.scenario import MODELS_DIR, PACKAGE_NAME, Scenario, ScenarioError
from diagrams.scene_geometry import (
    cube_base_height,
    footprint_box,
    scene_cube_pose,
    task_footprints,
    tool_pose,
    tube_pose,
    wall_pose,
    zone_pose,
)
from systems.baxter_names import FINGER_JOINTS, GRIPPER_MAX_OPENING, LEFT_ARM_JOINTS, RIGHT_ARM_JOINTS
from systems.messages import Pose2


def AddBaxter(plant: MultibodyPlant):
    parser = Parser(plant)
    parser.package_map().Add(PACKAGE_NAME, str(MODELS_DIR))
    (baxter,) = parser.AddModels(url=f"package://{PACKAGE_NAME}/baxter/baxter.urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base", baxter))
    return baxter


def AddSceneObjects(plant: MultibodyPlant, scenario: Scenario) -> None:
    """The table (welded) with, in the reach task, the zone drawn on it; the task's fixture (the tube, or the wall
    against the cube), the cube and the tools (free bodies resting on it)."""
    parser = Parser(plant)
    table, cube = scenario.table, scenario.cube
    AddTable(plant, table)
    fixture = fixture_name(scenario)
    if scenario.task == "reach":
        (zone,) = parser.AddModelsFromString(scene_models.zone_sdf(scenario.zone), "sdf")
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("zone", zone),
                         table_pose(zone_pose(scenario.zone), table.top_z))
        parser.AddModelsFromString(scene_models.wall_sdf(scenario.wall), "sdf")
        X_WFixture = wall_pose(scenario.zone, cube, scenario.wall)
    else:
        parser.AddModelsFromString(scene_models.tube_sdf(scenario.tube), "sdf")
        X_WFixture = tube_pose(scenario.tube)
    plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName(fixture), table_pose(X_WFixture, table.top_z))

    parser.AddModelsFromString(scene_models.cube_sdf(cube), "sdf")
    z = table.top_z + cube_base_height(scenario) + cube.size / 2
    plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName("cube"), table_pose(scene_cube_pose(scenario), z))

    for placement in scenario.tools:
        shape = scenario.shapes[placement.name]
        parser.AddModelsFromString(scene_models.tool_sdf(placement.name, shape, placement.color), "sdf")
        plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName(placement.name),
                                             table_pose(tool_pose(placement), table.top_z))


def fixture_name(scenario: Scenario) -> str:
    """The body of the task's fixture, what the cube lies against and the arm keeps clear of: the tube, or the
    wall."""
    return "wall" if scenario.task == "reach" else "tube"


def table_pose(pose: Pose2, z: float) -> RigidTransform:
    """A body's pose from its frame in the table plane, at height z."""
    return RigidTransform(RotationMatrix.MakeZRotation(pose.yaw), [pose.x, pose.y, z])


def rest_on_corner_points(plant: MultibodyPlant, scene_graph, bodies: list[str]) -> None:
    """The free `bodies` touch the table with their corner points only, and everything else with their boxes
    only (diagrams.scene_models): the cheap point contact where they rest, hydroelastic where they are used."""
    inspector = scene_graph.model_inspector()
    table = plant.GetCollisionGeometriesForBody(plant.GetBodyByName("table"))
    corners, boxes = [], []
    for name in bodies:
        for geometry in plant.GetCollisionGeometriesForBody(plant.GetBodyByName(name)):
            (corners if scene_models.CORNER_TAG in inspector.GetName(geometry) else boxes).append(geometry)
    others = [g for g in inspector.GetAllGeometryIds(Role.kProximity) if g not in table]
    scene_graph.collision_filter_manager().Apply(
        CollisionFilterDeclaration()
        .ExcludeBetween(GeometrySet(corners), GeometrySet(others))
        .ExcludeBetween(GeometrySet(boxes), GeometrySet(table)))


def set_pd_gains(plant: MultibodyPlant, scenario: Scenario) -> None:
    c = scenario.controller
    gains = dict(zip(RIGHT_ARM_JOINTS, zip(c.arm_kp, c.arm_kd, strict=True), strict=True))
    gains.update(zip(LEFT_ARM_JOINTS, zip(c.arm_kp, c.arm_kd, strict=True), strict=True))
    gains.update({j: (c.finger_kp, c.finger_kd) for j in FINGER_JOINTS})
    for i in range(plant.num_actuators()):
        actuator = plant.get_joint_actuator(JointActuatorIndex(i))
        kp, kd = gains[actuator.joint().name()]
        actuator.set_controller_gains(PdControllerGains(p=kp, d=kd))


def desired_state_map(plant: MultibodyPlant, baxter, left_posture) -> tuple[np.ndarray, np.ndarray]:
    """(D, y0) such that D @ [right arm q(7), v(7), gripper opening] + y0 is the desired state of Baxter's PD
    actuators, in actuator order: the right arm as given, each finger at half the opening (the right one
    mirrored), the left arm at rest in its tucked posture."""
    names = [plant.get_joint_actuator(i).joint().name() for i in plant.GetJointActuatorIndices(baxter)]
    nu = len(names)
    D, y0 = np.zeros((2 * nu, 15)), np.zeros(2 * nu)
    for k, joint in enumerate(RIGHT_ARM_JOINTS):
        D[names.index(joint), k] = D[nu + names.index(joint), 7 + k] = 1.0
    for joint, sign in zip(FINGER_JOINTS, (0.5, -0.5), strict=True):
        D[names.index(joint), 14] = sign
    for joint, q in zip(LEFT_ARM_JOINTS, left_posture, strict=True):
        y0[names.index(joint)] = q
    return D, y0


def make_renderer_params(scenario: Scenario) -> RenderEngineVtkParams:
    light = scenario.light
    return RenderEngineVtkParams(
        default_clear_color=[0.55, 0.57, 0.60],
        lights=[
            LightParameter(type="directional", frame="world", direction=[0.0, 0.0, -1.0],
                           intensity=light.intensity * (1.0 - light.fill)),
            LightParameter(type="directional", frame="camera", direction=[0.0, 0.0, 1.0],
                           intensity=light.intensity * light.fill),
        ])


def AddCameraScene(builder: DiagramBuilder, scenario: Scenario, plant: MultibodyPlant):
    """The cameras' own SceneGraph with the renderer, showing a copy of the plant's models posed from the plant's
    state. It takes the poses only when a camera renders; a renderer in the plant's own SceneGraph would have
    them pushed at every step of the plant (a quarter of a step's cost), whether anyone looks or not.
    Returns the copy (never simulated, only read for its frames) and the SceneGraph."""
    scene_graph = builder.AddNamedSystem("camera_scene_graph", SceneGraph())
    for name in sorted({config.renderer_name for config in (scenario.wrist_camera, scenario.global_camera)}):
        scene_graph.AddRenderer(name, MakeRenderEngineVtk(make_renderer_params(scenario)))
    copy = MultibodyPlant(0.0)
    copy.RegisterAsSourceForSceneGraph(scene_graph)
    AddBaxter(copy)
    AddSceneObjects(copy, scenario)
    copy.Finalize()
    poses = builder.AddNamedSystem("camera_scene_poses",
                                   MultibodyPositionToGeometryPose(copy, input_multibody_state=True))
    builder.Connect(plant.get_state_output_port(), poses.get_input_port())
    builder.Connect(poses.get_output_port(), scene_graph.get_source_pose_port(copy.get_source_id()))
    return copy, scene_graph


def AddCamera(builder: DiagramBuilder, plant: MultibodyPlant, scene_graph, config: CameraConfig) -> RgbdSensor:
    """An RgbdSensor for the camera `config`, on its base frame (the world, or a frame of `plant`), rendering from
    `scene_graph`."""
    color, depth = config.MakeCameras()
    if config.X_PB.base_frame in (None, "", "world"):
        parent, X_PB = scene_graph.world_frame_id(), config.X_PB.GetDeterministicValue()
    else:
        if not plant.HasFrameNamed(config.X_PB.base_frame):
            raise ScenarioError(f"{config.name}.X_PB.base_frame: {config.X_PB.base_frame!r} is not a frame of the "
                                f"plant")
        frame = plant.GetFrameByName(config.X_PB.base_frame)
        parent = plant.GetBodyFrameIdOrThrow(frame.body().index())
        X_PB = frame.GetFixedPoseInBodyFrame() @ config.X_PB.GetDeterministicValue()
    sensor = builder.AddSystem(RgbdSensor(parent, X_PB, color, depth))
    sensor.set_name(config.name)
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    return sensor


def AddTable(plant: MultibodyPlant, table) -> None:
    (table_model,) = Parser(plant).AddModelsFromString(scene_models.table_sdf(table), "sdf")
    X_WTable = RigidTransform([(table.x_min + table.x_max) / 2, (table.y_min + table.y_max) / 2, table.top_z])
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("table", table_model), X_WTable)


def hold_posture(system, context, scenario: Scenario) -> None:
    """Fixes the station's inputs (exported by `system`, in its `context`) to the scenario's right-arm
    posture at rest and its gripper opening: the arms hold still."""
    system.GetInputPort("right_arm.desired_state").FixValue(
        context, np.concatenate([scenario.right_arm_posture, np.zeros(7)]))
    system.GetInputPort("gripper.position_command").FixValue(context, [scenario.gripper_opening])


VIEWER_OFFSET = np.array([-0.5, -0.7, 0.95])  # from the point Meshcat's camera looks at to the camera


def viewer_camera(scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """Where Meshcat's camera starts and the point it looks at: the table between the task's scene (the tube, or
    the zone, the wall and the cube) and the tools, seen from the robot's side, above and behind its right arm,
    close enough that the table fills the view."""
    x0, y0, x1, y1 = footprint_box([p for _, polygons in task_footprints(scenario) for p in polygons])
    ys = [y0, y1, *(tool.y for tool in scenario.tools)]
    p_WTarget = np.array([(x0 + x1) / 2 - 0.05, (min(ys) + max(ys)) / 2, scenario.table.top_z])
    return p_WTarget + VIEWER_OFFSET, p_WTarget


def MakeStation(scenario: Scenario, meshcat: Meshcat | None = None) -> Diagram:
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
    baxter = AddBaxter(plant)
    AddSceneObjects(plant, scenario)
    set_pd_gains(plant, scenario)
    # Baxter compensates its own weight exactly (as its controller does), so its PD actuators carry only the
    # load and the motion; the objects keep their weight.
    plant.set_gravity_enabled(baxter, False)
    plant.Finalize()
    rest_on_corner_points(plant, scene_graph, [fixture_name(scenario), "cube"] + [t.name for t in scenario.tools])
    q0 = dict(zip(RIGHT_ARM_JOINTS, scenario.right_arm_posture, strict=True))
    q0.update(zip(LEFT_ARM_JOINTS, scenario.left_arm_posture, strict=True))
    q0.update(zip(FINGER_JOINTS, [scenario.gripper_opening / 2, -scenario.gripper_opening / 2], strict=True))
    for joint_name, q in q0.items():
        plant.GetJointByName(joint_name).set_default_positions([q])

    # Baxter's desired state from the two inputs, in C++ systems: they are evaluated at every step.
    gripper_limit = builder.AddNamedSystem("gripper_limit", Saturation([0.0], [GRIPPER_MAX_OPENING]))
    inputs = builder.AddNamedSystem("baxter_inputs", Multiplexer([14, 1]))
    D, y0 = desired_state_map(plant, baxter, scenario.left_arm_posture)
    command = builder.AddNamedSystem("baxter_command", AffineSystem(D=D, y0=y0))
    builder.Connect(gripper_limit.get_output_port(), inputs.get_input_port(1))
    builder.Connect(inputs.get_output_port(), command.get_input_port())
    builder.Connect(command.get_output_port(), plant.get_desired_state_input_port(baxter))

    camera_plant, camera_scene_graph = AddCameraScene(builder, scenario, plant)
    wrist, glob = (AddCamera(builder, camera_plant, camera_scene_graph, config)
                   for config in (scenario.wrist_camera, scenario.global_camera))

    builder.ExportInput(inputs.get_input_port(0), "right_arm.desired_state")
    builder.ExportInput(gripper_limit.get_input_port(), "gripper.position_command")
    builder.ExportOutput(plant.get_state_output_port(baxter), "baxter.state")
    builder.ExportOutput(plant.get_state_output_port(), "plant.state")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
    builder.ExportOutput(wrist.color_image_output_port(), "wrist_camera.rgb_image")
    builder.ExportOutput(glob.color_image_output_port(), "global_camera.rgb_image")
    builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")

    if meshcat is not None:
        MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat,
                                       MeshcatVisualizerParams(role=Role.kIllustration, prefix="illustration"))
        meshcat.SetCameraPose(*viewer_camera(scenario))
    diagram = builder.Build()
    diagram.set_name("station")
    return diagram
