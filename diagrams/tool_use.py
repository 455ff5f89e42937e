"""The whole tool-use diagram.

MakeToolUseDiagram wires the station, the ObjectDetector, the Translator, the PrologPlanner, the Behaviours
and the IK, visual-servoing and gripper controllers into one Diagram; every connection is a port, and no
system reads the plant's poses except the station's own cameras. Running it is diagrams/experiments/episode.py's.
"""

from pydrake.geometry import Meshcat
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder

from diagrams.scenario import Scenario
from diagrams.station import (
    AddBaxter,
    MakeIkWorld,
    MakeStation,
    camera_model,
    global_camera_pose,
    scene_knowledge,
    viewer_camera,
)
from systems.action_display import ActionDisplay, sign_pose
from systems.behaviours import Behaviours, BehaviourSettings
from systems.gripper_controller import GripperController
from systems.ik_controller import IkController
from systems.perception.object_detector import ObjectDetector
from systems.planner import PrologPlanner
from systems.tool_geometry import grasp_height
from systems.translator import Translator
from systems.visual_servo import VisualServo

SIGN_OFFSET = [0.25, 0.0, 0.35]  # from the point Meshcat's camera looks at to the sign with the action's name


def behaviour_settings(scenario: Scenario) -> BehaviourSettings:
    """Heights from the scene's known geometry: the table, the tube's floor plate and walls, the tools; how long a
    look of the global camera takes to come."""
    thickness = max((shape.thickness for shape in scenario.shapes.values()), default=0.015)
    grasp = grasp_height(thickness)
    tube = scenario.tube
    return BehaviourSettings(table_z=scenario.table.top_z, grasp_height=grasp,
                             transport_height=grasp + tube.floor_thickness + tube.wall_height + 0.04,
                             place_height=grasp + tube.floor_thickness + 0.002,
                             look_period=1.0 / scenario.global_camera.fps)


def MakeFkPlant() -> MultibodyPlant:
    """Baxter alone, for the forward kinematics of its cameras and gripper."""
    plant = MultibodyPlant(0.0)
    AddBaxter(plant)
    plant.Finalize()
    return plant


def MakeObjectDetector(scenario: Scenario, fk_plant: MultibodyPlant | None = None) -> ObjectDetector:
    """Perception for the scenario's cameras and scene."""
    return ObjectDetector(camera_model(scenario.global_camera), global_camera_pose(scenario.global_camera),
                          scenario.global_camera.fps, camera_model(scenario.wrist_camera), scenario.wrist_camera.fps,
                          scene_knowledge(scenario), fk_plant or MakeFkPlant())


def MakeToolUseDiagram(scenario: Scenario, tool: str | None = None, hypothesis=None,
                       meshcat: Meshcat | None = None) -> Diagram:
    """`tool` is the perception id of the tool to use (None: any the planner finds; the planner's `set_choice`
    chooses it later in a context); `hypothesis` the tool_pose clause the planner plans with, as [Head | Body]
    Terms with Vars (None: the paper's default)."""
    fk_plant = MakeFkPlant()
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario, meshcat))
    detector = builder.AddNamedSystem("object_detector", MakeObjectDetector(scenario, fk_plant))
    translator = builder.AddNamedSystem("translator", Translator())
    planner = builder.AddNamedSystem("planner", PrologPlanner(tool=tool, hypothesis=hypothesis))
    behaviours = builder.AddNamedSystem("behaviours", Behaviours(behaviour_settings(scenario)))
    ik_world, ik_plant = MakeIkWorld(scenario)
    ik = builder.AddNamedSystem("ik_controller", IkController(ik_world, ik_plant, scenario.right_arm_posture))
    gripper = builder.AddNamedSystem("gripper_controller", GripperController(scenario.controller.finger_kp))
    servo = builder.AddNamedSystem("visual_servo", VisualServo(
        fk_plant, camera_model(scenario.wrist_camera), scene_knowledge(scenario), scenario.wrist_camera.fps))

    connect = builder.Connect
    for camera in ("global_camera", "wrist_camera"):
        connect(station.GetOutputPort(f"{camera}.rgb_image"), detector.GetInputPort(f"{camera}.rgb_image"))
    connect(station.GetOutputPort("wrist_camera.rgb_image"), servo.GetInputPort("wrist_camera.rgb_image"))
    for system in (detector, ik, gripper, servo):
        connect(station.GetOutputPort("baxter.state"), system.GetInputPort("baxter.state"))
    connect(detector.GetOutputPort("primitive_states"), translator.GetInputPort("primitive_states"))
    connect(detector.GetOutputPort("primitive_states"), behaviours.GetInputPort("primitive_states"))
    connect(detector.GetOutputPort("primitive_states"), ik.GetInputPort("primitive_states"))
    connect(translator.GetOutputPort("abstract_state"), planner.GetInputPort("abstract_state"))
    connect(translator.GetOutputPort("primitive_goal"), behaviours.GetInputPort("primitive_goal"))
    connect(planner.GetOutputPort("active_action"), translator.GetInputPort("active_action"))
    connect(planner.GetOutputPort("active_action"), behaviours.GetInputPort("active_action"))
    connect(behaviours.GetOutputPort("controller_status"), planner.GetInputPort("controller_status"))
    connect(behaviours.GetOutputPort("arm_goal"), ik.GetInputPort("arm_goal"))
    connect(behaviours.GetOutputPort("gripper_goal"), gripper.GetInputPort("gripper_goal"))
    connect(behaviours.GetOutputPort("servo_request"), servo.GetInputPort("servo_request"))
    connect(ik.GetOutputPort("arm_status"), behaviours.GetInputPort("arm_status"))
    connect(gripper.GetOutputPort("gripper_status"), behaviours.GetInputPort("gripper_status"))
    connect(servo.GetOutputPort("servo_status"), behaviours.GetInputPort("servo_status"))
    connect(ik.GetOutputPort("right_arm.desired_state"), station.GetInputPort("right_arm.desired_state"))
    connect(gripper.GetOutputPort("gripper.position_command"), station.GetInputPort("gripper.position_command"))
    if meshcat is not None:
        p_WViewer, p_WTarget = viewer_camera(scenario)
        X_WSign = sign_pose(p_WTarget + SIGN_OFFSET, p_WViewer)
        display = builder.AddNamedSystem("action_display", ActionDisplay(meshcat, scenario.table.top_z, X_WSign))
        connect(planner.GetOutputPort("active_action"), display.GetInputPort("active_action"))
        connect(translator.GetOutputPort("primitive_goal"), display.GetInputPort("primitive_goal"))
    diagram = builder.Build()
    diagram.set_name("tool_use")
    return diagram
