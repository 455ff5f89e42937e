"""The whole tool-use diagram, and one episode of it.

MakeToolUseDiagram wires the station, the ObjectDetector, the Translator, the PrologPlanner, the Behaviours
and the IK, visual-servoing and gripper controllers into one Diagram; every connection is a port, and no
system reads the plant's poses except the station's own cameras. `run_episode` simulates it until the plan
completes or fails, or a time limit passes, and judges the outcome from the plant alone: the cube's centre
has left the tube and the tube was not dragged more than 2 cm.
"""

import dataclasses as dc
import json
import time

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder

from diagrams.meshcat_display import ActionDisplay
from diagrams.scenario import Scenario, ToolChoiceError
from diagrams.station import MakeIkWorld, MakeStation, add_baxter, hold_posture
from systems.baxter_names import BAXTER_JOINTS
from systems.behaviours import Behaviours, BehaviourSettings
from systems.gripper_controller import GripperController
from systems.ik_controller import IkController
from systems.perception import CameraModel, Knowledge, ObjectDetector
from systems.planner import ActiveAction, PrologPlanner
from systems.tool_geometry import grasp_height
from systems.translator import Translator, abstract_layer, abstract_state_of
from systems.visual_servo import VisualServo

TUBE_DRAG_LIMIT = 0.02
SETTLE_TIME = 0.5  # simulated after the plan ends, so the cube is at rest when it is judged
AT_REST_SPEED = 0.02  # rad/s (m/s for the fingers): the arm is at rest below this joint speed
FINAL_STATUSES = ("complete", "failed", "no_plan")


def behaviour_settings(scenario: Scenario) -> BehaviourSettings:
    """Heights from the scene's known geometry: the table, the tube's floor plate and walls, the tools."""
    thickness = max((shape.thickness for shape in scenario.shapes.values()), default=0.015)
    grasp = grasp_height(thickness)
    tube = scenario.tube
    return BehaviourSettings(table_z=scenario.table.top_z, grasp_height=grasp,
                             transport_height=grasp + tube.floor_thickness + tube.wall_height + 0.04,
                             place_height=grasp + tube.floor_thickness + 0.002)


def MakeToolUseDiagram(scenario: Scenario, tool: str | None = None, hypothesis=None,
                       meshcat: Meshcat | None = None) -> Diagram:
    """`tool` is the perception id of the tool to use (None: any the planner finds); `hypothesis` the tool_pose
    clause of the action models, as [Head | Body] Terms with Vars (None: the paper's default)."""
    prolog = abstract_layer()
    if hypothesis is None:
        prolog.once("actions:reset_tool_pose_hypothesis")
    else:
        prolog.once("actions:set_tool_pose_hypothesis", list(hypothesis))
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario, meshcat))
    detector = builder.AddNamedSystem("object_detector", ObjectDetector(scenario))
    translator = builder.AddNamedSystem("translator", Translator())
    planner = builder.AddNamedSystem("planner", PrologPlanner(tool=tool))
    behaviours = builder.AddNamedSystem("behaviours", Behaviours(behaviour_settings(scenario)))
    ik_world, ik_plant = MakeIkWorld(scenario)
    ik = builder.AddNamedSystem("ik_controller", IkController(ik_world, ik_plant, scenario.right_arm_posture))
    gripper = builder.AddNamedSystem("gripper_controller", GripperController(scenario.controller.finger_kp))
    fk_plant = MultibodyPlant(0.0)
    add_baxter(fk_plant)
    fk_plant.Finalize()
    servo = builder.AddNamedSystem("visual_servo", VisualServo(
        fk_plant, CameraModel.of(scenario.wrist_camera), Knowledge.of(scenario), scenario.wrist_camera.rate))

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
        display = builder.AddNamedSystem("action_display", ActionDisplay(meshcat, scenario.table.top_z))
        connect(planner.GetOutputPort("active_action"), display.GetInputPort("active_action"))
        connect(translator.GetOutputPort("primitive_goal"), display.GetInputPort("primitive_goal"))
    diagram = builder.Build()
    diagram.set_name("tool_use")
    return diagram


@dc.dataclass
class ActionRecord:
    name: str
    args: list[str]
    start: float
    end: float | None = None
    step: int = 0


@dc.dataclass
class Outcome:
    """One episode. `result` is success or failure (physics: did the cube leave the tube?) or error (the
    episode could not be carried out: IK failure, dropped tool, lost detection, no plan)."""

    result: str
    reason: str
    tool: str | None
    plan_status: str
    plan_reason: str
    actions: list[ActionRecord]
    abstract_state_before_pull: list[str]
    pose: dict | None
    cube_start: list[float]
    cube_end: list[float]
    tube_drag: float
    simulated_s: float
    wall_s: float

    def to_json(self) -> dict:
        return dc.asdict(self)

    def write(self, path) -> None:
        with open(path, "w") as f:
            json.dump(self.to_json(), f, indent=2)
            f.write("\n")


def judge(cube_end: np.ndarray, tube_start: np.ndarray, tube_end: np.ndarray) -> tuple[bool, float]:
    """The cube's centre is in front of the tube's mouth (the tube's frame is at the middle of its mouth),
    and the tube moved less than TUBE_DRAG_LIMIT."""
    drag = float(np.linalg.norm(tube_end[:2] - tube_start[:2]))
    return bool(cube_end[0] < tube_end[0] and drag < TUBE_DRAG_LIMIT), drag


class EpisodeRun:
    """One episode: the diagram, its simulator and what happened. `run` simulates until the plan completes or
    fails, or the time limit passes, then judges the outcome from the plant."""

    def __init__(self, scenario: Scenario, tool: str | None = None, hypothesis=None, meshcat: Meshcat | None = None,
                 live: bool = False):
        self.diagram = MakeToolUseDiagram(scenario, tool, hypothesis, meshcat)
        self.tool = tool
        self.meshcat = meshcat
        self.simulator = Simulator(self.diagram)
        if live:
            self.simulator.set_target_realtime_rate(1.0)
        self.context = self.simulator.get_mutable_context()
        self._plant = self.diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
        self._planner = self.diagram.GetSubsystemByName("planner")
        self._translator = self.diagram.GetSubsystemByName("translator")
        self._station = self.diagram.GetSubsystemByName("station")
        # What a learner watching the episode sees: (time, abstract state, whether the arm was at rest) at every
        # check.
        self.trace: list[tuple[float, tuple, bool]] = []
        self.before_pull: tuple = ()  # the abstract state when the pull began

    def _pose(self, name: str) -> np.ndarray:
        context = self._plant.GetMyContextFromRoot(self.context)
        return self._plant.GetBodyByName(name).EvalPoseInWorld(context).translation().copy()

    def _output(self, system, port: str):
        return system.GetOutputPort(port).Eval(system.GetMyContextFromRoot(self.context))

    def run(self, time_limit: float = 90.0, check_every: float = 0.05) -> Outcome:
        cube_start, tube_start = self._pose("cube"), self._pose("tube")
        actions: list[ActionRecord] = []
        pose = None
        active = ActiveAction()
        wall = time.perf_counter()
        if self.meshcat is not None:
            self.meshcat.StartRecording()
        while self.context.get_time() < time_limit:
            self.simulator.AdvanceTo(min(self.context.get_time() + check_every, time_limit))
            now = self.context.get_time()
            observed = self._output(self._translator, "abstract_state")
            speed = float(np.max(np.abs(self._output(self._station, "baxter.state")[len(BAXTER_JOINTS):])))
            self.trace.append((now, observed, speed < AT_REST_SPEED))
            active = self._output(self._planner, "active_action")
            if active.plan_status == "running" and (not actions or actions[-1].step != active.step):
                if actions:
                    actions[-1].end = now
                actions.append(ActionRecord(active.name, list(active.args), now, step=active.step))
                if active.name == "pull_cube":
                    self.before_pull = observed
            if active.name == "position_tool" and (pose is None or pose["step"] != active.step):
                goal = self._output(self._translator, "primitive_goal")
                if goal.step == active.step:
                    pose = {"step": goal.step, "solved": goal.solved, "dx": goal.dx, "dy": goal.dy,
                            "dropped": [str(t) for t in goal.dropped], "reason": goal.reason}
            if active.plan_status in FINAL_STATUSES:
                break
        if actions and actions[-1].end is None:
            actions[-1].end = self.context.get_time()
        self.simulator.AdvanceTo(self.context.get_time() + SETTLE_TIME)
        if self.meshcat is not None:
            self.meshcat.StopRecording()
            self.meshcat.PublishRecording()
        cube_end, tube_end = self._pose("cube"), self._pose("tube")
        success, drag = judge(cube_end, tube_start, tube_end)
        if success:
            result, reason = "success", "the cube left the tube"
        elif active.plan_status in ("failed", "no_plan"):
            result, reason = "error", active.reason
        elif active.plan_status == "complete":
            result, reason = "failure", ("the tube was dragged" if drag >= TUBE_DRAG_LIMIT
                                         else "the plan completed but the cube is still in the tube")
        else:
            result, reason = "error", f"time limit of {time_limit:g} s reached during {active.name or 'planning'}"
        return Outcome(result, reason, self.tool, active.plan_status, active.reason, actions,
                       [str(t) for t in self.before_pull], pose,
                       cube_start.tolist(), cube_end.tolist(), drag, self.context.get_time(),
                       time.perf_counter() - wall)


    def close(self) -> None:
        """Frees the diagram and its simulator; what the episode recorded (trace, before_pull) stays."""
        release_python_systems(self.diagram)
        self.diagram = self.simulator = self.context = None
        self._plant = self._planner = self._translator = self._station = None


def release_python_systems(diagram: Diagram) -> None:
    """Lets a diagram that is done with be freed. pydrake 1.51 (Python 3.11) never collects a Diagram that holds
    systems written in Python: the reference cycles between them, the diagram and its builder pass through
    attributes its garbage collector does not see, so every episode's diagram, with its plants, scene graphs and
    renderer, would stay in memory for good (40 to 100 MB each). Emptying the Python systems' attributes breaks
    those cycles; the diagram must not be used afterwards."""
    systems = [diagram]
    while systems:
        system = systems.pop()
        if isinstance(system, Diagram):
            systems.extend(system.GetSystems())
        elif not type(system).__module__.startswith("pydrake."):
            system.__dict__.clear()


def run_episode(scenario: Scenario, tool: str | None = None, hypothesis=None, time_limit: float = 90.0,
                meshcat: Meshcat | None = None) -> Outcome:
    run = EpisodeRun(scenario, tool, hypothesis, meshcat)
    outcome = run.run(time_limit)
    run.close()
    return outcome


def observe_scene(scenario: Scenario):
    """What the robot sees before anything moves: the detector's first record and its abstract state."""
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario))
    detector = builder.AddNamedSystem("object_detector", ObjectDetector(scenario))
    for camera in ("global_camera", "wrist_camera"):
        builder.Connect(station.GetOutputPort(f"{camera}.rgb_image"), detector.GetInputPort(f"{camera}.rgb_image"))
    builder.Connect(station.GetOutputPort("baxter.state"), detector.GetInputPort("baxter.state"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    hold_posture(station, station.GetMyMutableContextFromRoot(context), scenario)
    simulator.AdvanceTo(1e-3)
    states = detector.GetOutputPort("primitive_states").Eval(detector.GetMyContextFromRoot(context))
    del simulator, context
    release_python_systems(diagram)
    return states, abstract_state_of(states)


def teacher_tool_id(scenario: Scenario, name: str, states) -> str:
    """The perception id of the scenario's tool `name`: the teacher points at the tool on the table, i.e. the
    detected tool whose handle holds the point where that tool lies."""
    placement = {t.name: t for t in scenario.tools}.get(name)
    if placement is None:
        raise ToolChoiceError(f"{name!r} is not one of the tools {[t.name for t in scenario.tools]}")
    for tool in states.of_kind("tool"):
        box = tool.handle
        if box.x_min <= placement.x <= box.x_max and box.y_min - 0.01 <= placement.y <= box.y_max + 0.01:
            return tool.id
    raise ToolChoiceError(f"perception sees no tool where {name!r} lies ({placement.x}, {placement.y})")



def resolve_tool(scenario: Scenario, name: str | None) -> str:
    """The perception id of the tool to use: `name` is a tool of the scenario (the teacher points at it), a
    perception id (tool_1, ...), or None for the scenario's teacher_tool."""
    states, _ = observe_scene(scenario)
    if name is None:
        if not scenario.teacher_tool:
            raise ToolChoiceError("--tool: the scenario names no teacher_tool, so a tool must be given")
        return teacher_tool_id(scenario, scenario.teacher_tool, states)
    if name in scenario.shapes:
        return teacher_tool_id(scenario, name, states)
    seen = [t.id for t in states.of_kind("tool")]
    if name in seen:
        return name
    raise ToolChoiceError(f"--tool: {name!r} is neither a tool of the scenario {sorted(scenario.shapes)} "
                          f"nor a tool perception sees {seen}")
