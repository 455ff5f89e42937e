"""What each system of the tool-use diagram is told of the scenario, and the systems built with it.

The station (diagrams/station.py) is the world. The systems know of it only what a robot's software is set up
with, as plain values, never the plant's poses:
  ObjectDetector      both cameras' models and rates, the global camera's pose (the wrist camera's comes from
                      Baxter's kinematics, MakeFkPlant), and the scene's known heights and sizes (scene_knowledge)
  VisualServo         the wrist camera's model (with the rows its gripper hides) and rate, the scene knowledge,
                      Baxter's kinematics
  Behaviours          the heights the gripper works at and how long a look of the global camera takes to come
                      (behaviour_settings)
  IkController        a world of its own to keep clear of, Baxter, the table and the task fixture's shape (the
                      tube's, or the wall's: MakeIkWorld), and the right arm's home posture
  GripperController   the fingers' PD gain
  ActionDisplay       the table's height and where Meshcat's camera looks from
  Translator          the task (the tube, or reach: the literals it judges and the frame its solver works in)
  PrologPlanner       the task (its action models and its goal)
Beyond the task, the Translator and the PrologPlanner are told nothing of the scenario: they know what perception
reports.
"""

import dataclasses as dc
import functools

import numpy as np
from pydrake.geometry import Box, CollisionFilterDeclaration, Cylinder, GeometrySet, Meshcat
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.sensors import CameraConfig

from diagrams import scene_models
from diagrams.scenario import Scenario, ScenarioError, ToolShape
from diagrams.scene_geometry import tube_extent
from diagrams.station import AddBaxter, AddTable, fixture_name, viewer_camera
from systems.action_display import ActionDisplay, sign_pose
from systems.baxter_names import FINGER_JOINTS, WRIST_CAMERA_FRAME, WRIST_JOINT
from systems.behaviours import Behaviours, BehaviourSettings
from systems.gripper_controller import GripperController
from systems.ik_controller import IkController
from systems.perception.camera import CameraModel, rows_hidden_by_boxes
from systems.perception.object_detector import ObjectDetector
from systems.perception.shapes import Knowledge
from systems.planner import PrologPlanner
from systems.tool_geometry import grasp_height
from systems.translator import Translator
from systems.visual_servo import VisualServo

IK_FIXTURE_AWAY = -5.0  # x of the IK world's fixture while perception has not seen it: far out of reach
SIGN_OFFSET = [0.25, 0.0, 0.35]  # from the point Meshcat's camera looks at to the sign with the action's name


def camera_model(config: CameraConfig) -> CameraModel:
    """The pinhole model perception needs of a camera: its image size and intrinsics, as the sensor renders."""
    intrinsics = config.MakeCameras()[0].core().intrinsics()
    return CameraModel(intrinsics.width(), intrinsics.height(), intrinsics.focal_x(), intrinsics.focal_y(),
                       intrinsics.center_x(), intrinsics.center_y())


def wrist_camera_model(config: CameraConfig) -> CameraModel:
    """camera_model of the wrist camera, with the rows of its image the gripper hides (CameraModel.hidden_top)."""
    camera = camera_model(config)
    return dc.replace(camera, hidden_top=rows_the_hand_hides(camera, config.clipping_near))


@functools.cache
def rows_the_hand_hides(camera: CameraModel, near: float) -> int:
    """The wrist camera's first rows that the bodies its wrist joint carries (the hand, the gripper and its fingers
    at either end of their travel) hide, from their visual boxes in the camera's frame (a cylinder by the box
    around it)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    AddBaxter(plant)
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    camera_frame = plant.GetFrameByName(WRIST_CAMERA_FRAME)
    bodies = plant.GetBodiesKinematicallyAffectedBy([plant.GetJointByName(WRIST_JOINT).index()])
    fingers = [plant.GetJointByName(name) for name in FINGER_JOINTS]
    boxes = []
    for limits in ("position_lower_limits", "position_upper_limits"):
        context = plant.CreateDefaultContext()
        for joint in fingers:
            joint.set_translation(context, getattr(joint, limits)()[0])
        for body in bodies:
            X_CB = plant.CalcRelativeTransform(context, camera_frame, plant.get_body(body).body_frame())
            for geometry in plant.GetVisualGeometriesForBody(plant.get_body(body)):
                shape, X_BG = inspector.GetShape(geometry), inspector.GetPoseInFrame(geometry)
                if isinstance(shape, Box):
                    half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
                elif isinstance(shape, Cylinder):
                    half = np.array([shape.radius(), shape.radius(), shape.length() / 2])
                else:
                    raise ScenarioError(f"the wrist camera's hidden rows: the gripper's visual {type(shape).__name__} "
                                        f"of {plant.get_body(body).name()} is neither a box nor a cylinder")
                X_CG = X_CB @ X_BG
                boxes.append((X_CG.rotation().matrix(), X_CG.translation(), half))
    return rows_hidden_by_boxes(camera, boxes, near)


def global_camera_pose(config: CameraConfig) -> RigidTransform:
    """X_WC of the global camera."""
    return config.X_PB.GetDeterministicValue()


def tool_thickness(scenario: Scenario) -> float:
    """The one thickness of the scenario's tools, which perception and the behaviours take as known (a scene
    without tools: a tool's default)."""
    thicknesses = {shape.thickness for shape in scenario.shapes.values()}
    if len(thicknesses) > 1:
        raise ScenarioError(f"perception assumes one tool thickness, the scenario's tools have {sorted(thicknesses)}")
    return thicknesses.pop() if thicknesses else ToolShape().thickness


def scene_knowledge(scenario: Scenario) -> Knowledge:
    """The background knowledge perception has of the scene: the heights of the planes objects are bounded by, the
    sizes of the cube, the tube (or the wall and the zone) and the tools as far as classification needs them, and
    the table."""
    table = scenario.table
    top = table.top_z
    if scenario.task == "reach":
        wall, zone = scenario.wall, scenario.zone
        # No tube: its planes are the table's.
        return Knowledge(top, top, top, scenario.cube.size, tool_thickness(scenario), None,
                         (table.x_min, table.y_min, table.x_max, table.y_max), kinds=("cube", "wall", "zone"),
                         wall_size=(wall.length, wall.width, wall.height),
                         zone_size=(zone.length, zone.width, scene_models.ZONE_RAISE))
    tube = scenario.tube
    x0, y0, x1, y1 = tube_extent(tube)
    return Knowledge(top, top + tube.floor_thickness, top + tube.floor_thickness + tube.wall_height,
                     scenario.cube.size, tool_thickness(scenario), (x1 - x0, y1 - y0),
                     (table.x_min, table.y_min, table.x_max, table.y_max))


def behaviour_settings(scenario: Scenario) -> BehaviourSettings:
    """Heights from the scene's known geometry: the table, the tube's floor plate and walls (or the wall), the
    tools; how long a look of the global camera takes to come."""
    grasp = grasp_height(tool_thickness(scenario))
    if scenario.task == "reach":
        return BehaviourSettings(task=scenario.task, pull_until="cube_at", clear_margin=0.02,
                                 table_z=scenario.table.top_z, grasp_height=grasp,
                                 transport_height=grasp + scenario.wall.height + 0.04, place_height=grasp + 0.002,
                                 look_period=1.0 / scenario.global_camera.fps)
    tube = scenario.tube
    return BehaviourSettings(task=scenario.task, table_z=scenario.table.top_z, grasp_height=grasp,
                             transport_height=grasp + tube.floor_thickness + tube.wall_height + 0.04,
                             place_height=grasp + tube.floor_thickness + 0.002,
                             look_period=1.0 / scenario.global_camera.fps)


def MakeFkPlant() -> MultibodyPlant:
    """Baxter alone, for the forward kinematics of its cameras and gripper."""
    plant = MultibodyPlant(0.0)
    AddBaxter(plant)
    plant.Finalize()
    return plant


def MakeIkWorld(scenario: Scenario) -> tuple[Diagram, MultibodyPlant]:
    """Baxter, the table and the task's fixture (the tube, or the wall), in a plant of the controllers' own: what
    inverse kinematics keeps clear of. The fixture's shape is known; where it is, the controllers learn from
    perception (IkController puts it there before each solve), so its body here starts far away."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    AddBaxter(plant)
    AddTable(plant, scenario.table)
    model = (scene_models.wall_sdf(scenario.wall, corner_points=False) if scenario.task == "reach"
             else scene_models.tube_sdf(scenario.tube, corner_points=False))
    Parser(plant).AddModelsFromString(model, "sdf")
    fixture = plant.GetBodyByName(fixture_name(scenario))
    plant.SetDefaultFloatingBaseBodyPose(fixture, RigidTransform([IK_FIXTURE_AWAY, 0.0, scenario.table.top_z]))
    plant.Finalize()
    # Only the robot's distance to the scene counts: the fixture stands on the table.
    scene = plant.GetCollisionGeometriesForBody(plant.GetBodyByName("table"))
    scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeBetween(
        GeometrySet(plant.GetCollisionGeometriesForBody(fixture)), GeometrySet(scene)))
    return builder.Build(), plant


def MakeObjectDetector(scenario: Scenario, fk_plant: MultibodyPlant | None = None) -> ObjectDetector:
    """Perception for the scenario's cameras and scene."""
    return ObjectDetector(camera_model(scenario.global_camera), global_camera_pose(scenario.global_camera),
                          scenario.global_camera.fps, wrist_camera_model(scenario.wrist_camera),
                          scenario.wrist_camera.fps, scene_knowledge(scenario), fk_plant or MakeFkPlant())


def MakeVisualServo(scenario: Scenario, fk_plant: MultibodyPlant | None = None) -> VisualServo:
    """The visual servo for the scenario's wrist camera and scene."""
    return VisualServo(fk_plant or MakeFkPlant(), wrist_camera_model(scenario.wrist_camera), scene_knowledge(scenario),
                       scenario.wrist_camera.fps)


def MakeBehaviours(scenario: Scenario) -> Behaviours:
    return Behaviours(behaviour_settings(scenario))


def MakeTranslator(scenario: Scenario) -> Translator:
    """The translator of the scenario's task."""
    return Translator(scenario.task)


def MakePlanner(scenario: Scenario, tool: str | None = None, hypothesis=None) -> PrologPlanner:
    """The planner of the scenario's task, with `tool` and the tool_pose `hypothesis` (None: any tool; the task's
    default hypothesis)."""
    return PrologPlanner(scenario.task, tool=tool, hypothesis=hypothesis)


def MakeIkController(scenario: Scenario) -> IkController:
    """The IK controller in its own world, the right arm at the scenario's home posture."""
    return IkController(*MakeIkWorld(scenario), scenario.right_arm_posture)


def MakeGripperController(scenario: Scenario) -> GripperController:
    return GripperController(scenario.controller.finger_kp)


def MakeActionDisplay(scenario: Scenario, meshcat: Meshcat) -> ActionDisplay:
    """The sign naming the running action, above the table where Meshcat's camera looks at it."""
    p_WViewer, p_WTarget = viewer_camera(scenario)
    return ActionDisplay(meshcat, scenario.table.top_z, sign_pose(p_WTarget + SIGN_OFFSET, p_WViewer))
