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
The arms are driven by the plant's own PD-controlled actuators with gravity compensation fed forward; the left
arm holds the scenario's tucked posture. The cameras are Drake's CameraConfig made into plain RgbdSensors, so an
image is rendered only when a downstream system asks for it (ApplyCameraConfig would add a sensor that renders
and publishes at a fixed rate).

The builders also give what the systems need to know of the station, as plain values: the cameras' models and
poses and the scene's known heights and sizes (camera_model, global_camera_pose, scene_knowledge).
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
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import JointActuatorIndex, PdControllerGains
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.sensors import CameraConfig, RgbdSensor

from diagrams import scene_models
from diagrams.scenario import MODELS_DIR, PACKAGE_NAME, Scenario, ScenarioError
from systems.baxter_command import BaxterCommand
from systems.baxter_names import FINGER_JOINTS, LEFT_ARM_JOINTS, RIGHT_ARM_JOINTS
from systems.gravity_compensation import GravityCompensation
from systems.messages import Pose2
from systems.perception.camera import CameraModel
from systems.perception.shapes import Knowledge
from systems.scene_geometry import cube_pose, tool_pose, tube_extent, tube_pose


def AddBaxter(plant: MultibodyPlant):
    parser = Parser(plant)
    parser.package_map().Add(PACKAGE_NAME, str(MODELS_DIR))
    (baxter,) = parser.AddModels(url=f"package://{PACKAGE_NAME}/baxter/baxter.urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base", baxter))
    return baxter


def AddSceneObjects(plant: MultibodyPlant, scenario: Scenario) -> None:
    """The table (welded) and the tube, the cube and the tools (free bodies resting on it)."""
    parser = Parser(plant)
    table, tube, cube = scenario.table, scenario.tube, scenario.cube
    AddTable(plant, table)

    parser.AddModelsFromString(scene_models.tube_sdf(tube), "sdf")
    plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName("tube"), table_pose(tube_pose(tube), table.top_z))

    parser.AddModelsFromString(scene_models.cube_sdf(cube), "sdf")
    z = table.top_z + tube.floor_thickness + cube.size / 2
    plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName("cube"), table_pose(cube_pose(tube, cube), z))

    for placement in scenario.tools:
        shape = scenario.shapes[placement.name]
        parser.AddModelsFromString(scene_models.tool_sdf(placement.name, shape, placement.color), "sdf")
        plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName(placement.name),
                                             table_pose(tool_pose(placement), table.top_z))


def table_pose(pose: Pose2, z: float) -> RigidTransform:
    """A body's pose from its frame in the table plane, at height z."""
    return RigidTransform(RotationMatrix.MakeZRotation(pose.yaw), [pose.x, pose.y, z])


def set_pd_gains(plant: MultibodyPlant, scenario: Scenario) -> None:
    c = scenario.controller
    gains = dict(zip(RIGHT_ARM_JOINTS, zip(c.arm_kp, c.arm_kd, strict=True), strict=True))
    gains.update(zip(LEFT_ARM_JOINTS, zip(c.arm_kp, c.arm_kd, strict=True), strict=True))
    gains.update({j: (c.finger_kp, c.finger_kd) for j in FINGER_JOINTS})
    for i in range(plant.num_actuators()):
        actuator = plant.get_joint_actuator(JointActuatorIndex(i))
        kp, kd = gains[actuator.joint().name()]
        actuator.set_controller_gains(PdControllerGains(p=kp, d=kd))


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


def camera_model(config: CameraConfig) -> CameraModel:
    """The pinhole model perception needs of a camera: its image size and intrinsics, as the sensor renders."""
    intrinsics = config.MakeCameras()[0].core().intrinsics()
    return CameraModel(intrinsics.width(), intrinsics.height(), intrinsics.focal_x(), intrinsics.focal_y(),
                       intrinsics.center_x(), intrinsics.center_y())


def global_camera_pose(config: CameraConfig) -> RigidTransform:
    """X_WC of the global camera."""
    return config.X_PB.GetDeterministicValue()


def scene_knowledge(scenario: Scenario) -> Knowledge:
    """The background knowledge perception has of the scene: the heights of the planes objects are bounded by, the
    sizes of the cube, the tube and the tools as far as classification needs them, and the table."""
    tube, table = scenario.tube, scenario.table
    thicknesses = {shape.thickness for shape in scenario.shapes.values()}
    if len(thicknesses) > 1:
        raise ScenarioError(f"perception assumes one tool thickness, the scenario's tools have {sorted(thicknesses)}")
    thickness = thicknesses.pop() if thicknesses else 0.015
    top = table.top_z
    x0, y0, x1, y1 = tube_extent(tube)
    return Knowledge(top, top + tube.floor_thickness, top + tube.floor_thickness + tube.wall_height,
                     scenario.cube.size, thickness, (x1 - x0, y1 - y0),
                     (table.x_min, table.y_min, table.x_max, table.y_max))


def AddCamera(builder: DiagramBuilder, plant: MultibodyPlant, scene_graph, config: CameraConfig) -> RgbdSensor:
    """An RgbdSensor for the camera `config`, on its base frame (the world, or a frame of the plant)."""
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


IK_TUBE_AWAY = -5.0  # x of the IK world's tube while perception has not seen one: far out of reach


def MakeIkWorld(scenario: Scenario) -> tuple[Diagram, MultibodyPlant]:
    """Baxter, the table and the tube, in a plant of the controllers' own: what inverse kinematics keeps clear
    of. The tube's shape is known; where it is, the controllers learn from perception (IkController puts it
    there before each solve), so its body here starts far away."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    AddBaxter(plant)
    AddTable(plant, scenario.table)
    Parser(plant).AddModelsFromString(scene_models.tube_sdf(scenario.tube), "sdf")
    tube = plant.GetBodyByName("tube")
    plant.SetDefaultFloatingBaseBodyPose(tube, RigidTransform([IK_TUBE_AWAY, 0.0, scenario.table.top_z]))
    plant.Finalize()
    # Only the robot's distance to the scene counts: the tube stands on the table.
    scene = plant.GetCollisionGeometriesForBody(plant.GetBodyByName("table"))
    scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeBetween(
        GeometrySet(plant.GetCollisionGeometriesForBody(tube)), GeometrySet(scene)))
    return builder.Build(), plant


def hold_posture(system, context, scenario: Scenario) -> None:
    """Fixes the station's inputs (exported by `system`, in its `context`) to the scenario's right-arm
    posture at rest and its gripper opening: the arms hold still."""
    system.GetInputPort("right_arm.desired_state").FixValue(
        context, np.concatenate([scenario.right_arm_posture, np.zeros(7)]))
    system.GetInputPort("gripper.position_command").FixValue(context, [scenario.gripper_opening])


def MakeStation(scenario: Scenario, meshcat: Meshcat | None = None) -> Diagram:
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
    baxter = AddBaxter(plant)
    AddSceneObjects(plant, scenario)
    set_pd_gains(plant, scenario)
    plant.Finalize()
    q0 = dict(zip(RIGHT_ARM_JOINTS, scenario.right_arm_posture, strict=True))
    q0.update(zip(LEFT_ARM_JOINTS, scenario.left_arm_posture, strict=True))
    q0.update(zip(FINGER_JOINTS, [scenario.gripper_opening / 2, -scenario.gripper_opening / 2], strict=True))
    for joint_name, q in q0.items():
        plant.GetJointByName(joint_name).set_default_positions([q])

    command = builder.AddNamedSystem("baxter_command", BaxterCommand(plant, baxter, scenario.left_arm_posture))
    builder.Connect(command.get_output_port(), plant.get_desired_state_input_port(baxter))
    gravity = builder.AddNamedSystem("gravity_compensation", GravityCompensation(plant, baxter))
    builder.Connect(plant.get_state_output_port(), gravity.get_input_port())
    builder.Connect(gravity.get_output_port(), plant.get_actuation_input_port(baxter))

    cameras = (scenario.wrist_camera, scenario.global_camera)
    for name in sorted({config.renderer_name for config in cameras}):
        scene_graph.AddRenderer(name, MakeRenderEngineVtk(make_renderer_params(scenario)))
    wrist, glob = (AddCamera(builder, plant, scene_graph, config) for config in cameras)

    builder.ExportInput(command.GetInputPort("right_arm.desired_state"), "right_arm.desired_state")
    builder.ExportInput(command.GetInputPort("gripper.position_command"), "gripper.position_command")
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
    diagram = builder.Build()
    diagram.set_name("station")
    return diagram
