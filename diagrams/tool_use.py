"""The whole tool-use diagram.

MakeToolUseDiagram wires the station, the ObjectDetector, the Translator, the PrologPlanner, the Behaviours
and the IK, visual-servoing and gripper controllers into one Diagram; every connection is a port, and no
system reads the plant's poses except the station's own cameras. What each system is told of the scenario is
diagrams/system_config.py's. Running it is diagrams/experiments/episode.py's.
"""

from pydrake.geometry import Meshcat
from pydrake.systems.framework import Diagram, DiagramBuilder

from diagrams.scenario import Scenario
from diagrams.station import MakeStation
from diagrams.system_config import (
    MakeActionDisplay,
    MakeBehaviours,
    MakeFkPlant,
    MakeGripperController,
    MakeIkController,
    MakeObjectDetector,
    MakePlanner,
    MakeTranslator,
    MakeVisualServo,
)


def MakeToolUseDiagram(scenario: Scenario, tool: str | None = None, hypothesis=None,
                       meshcat: Meshcat | None = None) -> Diagram:
    """`tool` is the perception id of the tool to use (None: any the planner finds; the planner's `set_choice`
    chooses it later in a context); `hypothesis` the tool_pose clause the planner plans with, as [Head | Body]
    Terms with Vars (None: the paper's default for the scenario's task)."""
    fk_plant = MakeFkPlant()
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario, meshcat))
    detector = builder.AddNamedSystem("object_detector", MakeObjectDetector(scenario, fk_plant))
    translator = builder.AddNamedSystem("translator", MakeTranslator(scenario))
    planner = builder.AddNamedSystem("planner", MakePlanner(scenario, tool, hypothesis))
    behaviours = builder.AddNamedSystem("behaviours", MakeBehaviours(scenario))
    ik = builder.AddNamedSystem("ik_controller", MakeIkController(scenario))
    gripper = builder.AddNamedSystem("gripper_controller", MakeGripperController(scenario))
    servo = builder.AddNamedSystem("visual_servo", MakeVisualServo(scenario, fk_plant))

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
        display = builder.AddNamedSystem("action_display", MakeActionDisplay(scenario, meshcat))
        connect(planner.GetOutputPort("active_action"), display.GetInputPort("active_action"))
        connect(translator.GetOutputPort("primitive_goal"), display.GetInputPort("primitive_goal"))
    diagram = builder.Build()
    diagram.set_name("tool_use")
    return diagram
