"""ObjectDetector: perception as a system, the paper's /pri_states from the two cameras; and when it looks.

Rendering is paid for only when a camera is looked through, and a camera is looked through only when what it
shows is needed (`wrist_look_needed`):
- the global camera, at its rate, always: it gives the world (the cube, the tube or the wall and the zone, the
  tools), which the translator, the planner and a learner watching the episode read throughout, and which may
  change whenever the arm acts;
- the wrist camera only when it can tell what the global camera cannot: at its rate while the fingers are as far
  apart as some tool's handle is wide and nothing is held yet (a grasp may begin: the camera sees whether a handle
  is between the fingers); every WRIST_LOOK_PERIOD while a tool is held (to correct where the tool sits in the
  gripper: in between, the tool goes where the gripper takes it, by the arm's forward kinematics, no image needed);
  and every WRIST_LOOK_PERIOD while the hand is low over the table (WRIST_LOOK_HEIGHT), where it sees the objects
  below it whole and sharper than the global camera does. With the arm at home, beside the table, or high above
  it, the wrist camera is not looked through. (The visual servo looks through it on its own, when it servos.)
Every look is logged (`looks`), so that renders can be counted where they are needed.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import EventStatus, LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from systems.baxter_names import FINGER_JOINTS, FINGERTIP_OVERLAP, GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.messages import Immutable, PrimitiveStates
from systems.perception.camera import CameraModel, checked_pixels
from systems.perception.detection import detect_objects
from systems.perception.held_tool import GRIP_TOLERANCE, Grasp
from systems.perception.record import carried_record, world_record, wrist_record
from systems.perception.shapes import Knowledge

WRIST_LOOK_HEIGHT = 0.35  # the hand this low above the table (metres, the gripper frame) looks at what is below
WRIST_LOOK_PERIOD = 0.5  # seconds between two looks at a held tool or at what is below the hand


def wrist_look_needed(record: PrimitiveStates, grasp: Grasp | None, X_WG: RigidTransform, opening: float,
                      knowledge: Knowledge, since_last_look: float) -> bool:
    """Whether the wrist camera can tell something the global camera cannot, `since_last_look` seconds after its
    last look (the module's doc)."""
    if not record.valid:
        return False  # the wrist camera refines the world the global camera gives
    if grasp is not None:
        return since_last_look >= WRIST_LOOK_PERIOD - 1e-9
    gap = opening - FINGERTIP_OVERLAP
    if any(abs(gap - o.handle.width_y) < GRIP_TOLERANCE for o in record.of_kind("tool")):
        return True
    x, y, z = X_WG.translation()
    if knowledge.table is not None:
        x_min, y_min, x_max, y_max = knowledge.table
        if not (x_min <= x <= x_max and y_min <= y <= y_max):
            return False
    return z - knowledge.table_z <= WRIST_LOOK_HEIGHT and since_last_look >= WRIST_LOOK_PERIOD - 1e-9


@dataclass(frozen=True)
class LookLog(Immutable):
    """When each camera was looked through (simulated seconds)."""

    global_camera: tuple[float, ...] = ()
    wrist_camera: tuple[float, ...] = ()


class ObjectDetector(LeafSystem):
    """Perception: the paper's /pri_states from the two cameras (Algorithm 1 on each image).

    Input ports
      global_camera.rgb_image   ImageRgba8U from the camera above the table
      wrist_camera.rgb_image    ImageRgba8U from the right hand camera
      baxter.state              [q(16), v(16)] of Baxter (the station's order): the wrist camera's and the
                                gripper's poses by forward kinematics, and the fingers' opening
    Output port
      primitive_states          PrimitiveStates: the latest record

    `global_camera` and `wrist_camera` are the cameras' models, `X_WGlobal` the global camera's pose, the rates how
    often each may be looked through (Hz), `knowledge` what is known of the scene, `fk_plant` a plant with Baxter
    for the forward kinematics of the wrist camera and the gripper.

    A periodic update at each camera's rate looks through it if it is needed (the module's doc) and stores the new
    record in the abstract state; the output copies it. A forced unrestricted update looks through both cameras
    at once (for tests and snapshots).
    """

    def __init__(self, global_camera: CameraModel, X_WGlobal: RigidTransform, global_rate: float,
                 wrist_camera: CameraModel, wrist_rate: float, knowledge: Knowledge, fk_plant: MultibodyPlant):
        super().__init__()
        self._knowledge = knowledge
        self._global_camera = global_camera
        self._wrist_camera = wrist_camera
        self._X_WGlobal = X_WGlobal
        self._plant = fk_plant
        self._plant_context = fk_plant.CreateDefaultContext()
        self._camera_frame = self._plant.GetFrameByName(WRIST_CAMERA_FRAME)
        self._gripper_frame = self._plant.GetFrameByName(GRIPPER_FRAME)
        self._fingers = [self._plant.GetJointByName(name).position_start() for name in FINGER_JOINTS]

        self._global_image = self.DeclareAbstractInputPort(
            "global_camera.rgb_image", AbstractValue.Make(ImageRgba8U(global_camera.width, global_camera.height)))
        self._wrist_image = self.DeclareAbstractInputPort(
            "wrist_camera.rgb_image", AbstractValue.Make(ImageRgba8U(wrist_camera.width, wrist_camera.height)))
        self._baxter_state = self.DeclareVectorInputPort("baxter.state", 2 * self._plant.num_positions())
        self._record = self.DeclareAbstractState(AbstractValue.Make(
            PrimitiveStates(valid=False, reason="no image has been looked at yet")))
        self._grasp = self.DeclareAbstractState(AbstractValue.Make(None))
        self._looks = self.DeclareAbstractState(AbstractValue.Make(LookLog()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(1.0 / global_rate, 0.0, self._look_globally)
        self.DeclarePeriodicUnrestrictedUpdateEvent(1.0 / wrist_rate, 0.0, self._look_from_wrist_if_needed)
        self.DeclareForcedUnrestrictedUpdateEvent(self._look_with_both)
        self.DeclareStateOutputPort("primitive_states", self._record)

    def looks(self, context) -> LookLog:
        """When each camera was looked through, in this system's `context`."""
        return context.get_abstract_state(self._looks).get_value()

    def _log(self, context, state, camera: str) -> None:
        log = state.get_abstract_state(self._looks).get_value()
        state.get_mutable_abstract_state(self._looks).set_value(
            replace(log, **{camera: (*getattr(log, camera), context.get_time())}))

    def _look_with_both(self, context, state) -> EventStatus:
        self._look_globally(context, state)
        return self._look_from_wrist(context, state, *self._hand(context))

    # Simultaneous updates share `state`: each reads what the one before it wrote.
    def _look_globally(self, context, state) -> EventStatus:
        rgb = checked_pixels(self._global_image.Eval(context), self._global_camera, "global_camera.rgb_image")
        self._log(context, state, "global_camera")
        view = detect_objects(rgb, self._global_camera, self._X_WGlobal, self._knowledge)
        previous = state.get_abstract_state(self._record).get_value()
        grasp = state.get_abstract_state(self._grasp).get_value()
        record = world_record(previous, view, context.get_time(), grasp, self._knowledge.kinds)
        state.get_mutable_abstract_state(self._record).set_value(record)
        if not record.valid:
            state.get_mutable_abstract_state(self._grasp).set_value(None)
        return EventStatus.Succeeded()

    def _hand(self, context) -> tuple[RigidTransform, RigidTransform, float]:
        """The wrist camera's and the gripper's poses, and the fingers' opening, from Baxter's joint state."""
        q = self._baxter_state.Eval(context)[:self._plant.num_positions()]
        self._plant.SetPositions(self._plant_context, q)
        return (self._camera_frame.CalcPoseInWorld(self._plant_context),
                self._gripper_frame.CalcPoseInWorld(self._plant_context),
                float(q[self._fingers[0]] - q[self._fingers[1]]))

    def _look_from_wrist_if_needed(self, context, state) -> EventStatus:
        X_WC, X_WG, opening = self._hand(context)
        record = state.get_abstract_state(self._record).get_value()
        grasp = state.get_abstract_state(self._grasp).get_value()
        looks = state.get_abstract_state(self._looks).get_value().wrist_camera
        since = context.get_time() - looks[-1] if looks else float("inf")
        if wrist_look_needed(record, grasp, X_WG, opening, self._knowledge, since):
            return self._look_from_wrist(context, state, X_WC, X_WG, opening)
        if grasp is None:
            return EventStatus.DidNothing()
        # Between looks, the held tool goes with the gripper.
        record, grasp = carried_record(record, grasp, X_WG, opening, context.get_time())
        state.get_mutable_abstract_state(self._record).set_value(record)
        state.get_mutable_abstract_state(self._grasp).set_value(grasp)
        return EventStatus.Succeeded()

    def _look_from_wrist(self, context, state, X_WC: RigidTransform, X_WG: RigidTransform,
                         opening: float) -> EventStatus:
        previous = state.get_abstract_state(self._record).get_value()
        if not previous.valid:
            return EventStatus.DidNothing()  # the wrist camera refines the world the global camera gives
        rgb = checked_pixels(self._wrist_image.Eval(context), self._wrist_camera, "wrist_camera.rgb_image")
        self._log(context, state, "wrist_camera")
        record, grasp = wrist_record(previous, state.get_abstract_state(self._grasp).get_value(), rgb,
                                     self._wrist_camera, X_WC, X_WG, opening, self._knowledge, context.get_time())
        state.get_mutable_abstract_state(self._record).set_value(record)
        state.get_mutable_abstract_state(self._grasp).set_value(grasp)
        return EventStatus.Succeeded()
