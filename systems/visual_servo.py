"""VisualServo: image-based visual servoing of the hand over a tool (section 4.3 and Fig. 2b of the paper).

The error is measured in the wrist camera's image: the pixel of the chosen tool's grasp point against the
pixel straight under the gripper, both on the plane of the tool's top face. Knowing the camera's height over
that plane (from the arm's forward kinematics) turns the pixel error into a displacement in the table plane,
and each correction moves the gripper by a fraction of it. The servo looks, then moves, then looks again once
the arm is still, until the error is under the tolerance; then the hand can descend straight down to take
the tool. The tool may be centimetres from where the global camera saw it.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from systems.baxter_names import BAXTER_JOINTS, GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.messages import ServoRequest, ServoStatus
from systems.perception.camera import CameraModel, checked_pixels, plane_to_pixels
from systems.perception.held_tool import handle_bands
from systems.perception.shapes import Knowledge
from systems.tool_geometry import grasp_point


@dataclass(frozen=True)
class ServoSettings:
    gain: float = 0.8
    tolerance: float = 0.002  # metres in the table plane
    max_corrections: int = 12
    # The tool must be within this distance of where it was expected, or the servo has lost it.
    search_radius: float = 0.06
    still_speed: float = 0.01  # rad/s: the arm counts as still below this joint speed


def image_error(rgb: np.ndarray, camera: CameraModel, X_WC, knowledge: Knowledge, p_WG: np.ndarray,
                expected_xy: np.ndarray, search_radius: float):
    """(pixel error, displacement): the pixel of the grasp point of the handle nearest `expected_xy` in the
    wrist image minus the pixel straight under the gripper, both on the plane of the handles' top faces, and
    the same error in metres in W (the plane's known depth under the camera scales it). None when no handle
    is near enough."""
    z = knowledge.table_z + knowledge.tool_thickness
    # The bands whose front end, which the grasp point is measured from, is in view.
    points = [band.pose.apply(grasp_point(band.box)) for band in handle_bands(rgb, camera, X_WC, knowledge, z)
              if band.ends_in_view[0]]
    points = [p for p in points if np.linalg.norm(p - expected_xy) <= search_radius]
    if not points:
        return None
    grasp_xy = min(points, key=lambda p: np.linalg.norm(p - expected_xy))
    grasp_pixel, under_gripper_pixel = plane_to_pixels(np.vstack([grasp_xy, p_WG[:2]]), z, camera, X_WC)
    return grasp_pixel - under_gripper_pixel, grasp_xy - p_WG[:2]


class VisualServo(LeafSystem):
    """Inputs `wrist_camera.rgb_image`, `baxter.state` and `servo_request` (ServoRequest); output
    `servo_status` (ServoStatus), from its state. `fk_plant` is a plant with Baxter for forward kinematics."""

    def __init__(self, fk_plant, camera: CameraModel, knowledge: Knowledge, rate: float,
                 settings: ServoSettings = ServoSettings()):
        super().__init__()
        self._plant = fk_plant
        self._plant_context = fk_plant.CreateDefaultContext()
        self._rows = [fk_plant.GetJointByName(n).position_start() for n in BAXTER_JOINTS]
        self._camera, self._knowledge, self._settings = camera, knowledge, settings
        self._image = self.DeclareAbstractInputPort("wrist_camera.rgb_image", AbstractValue.Make(ImageRgba8U()))
        self._state = self.DeclareVectorInputPort("baxter.state", 2 * len(BAXTER_JOINTS))
        self._request = self.DeclareAbstractInputPort("servo_request", AbstractValue.Make(ServoRequest()))
        self._status = self.DeclareAbstractState(AbstractValue.Make(ServoStatus()))
        self._looks = self.DeclareAbstractState(AbstractValue.Make(()))  # when it looked through the camera
        self.DeclarePeriodicUnrestrictedUpdateEvent(1.0 / rate, 0.0, self._update)
        self.DeclareAbstractOutputPort("servo_status", lambda: AbstractValue.Make(ServoStatus()),
                                       lambda context, output: output.set_value(
                                           context.get_abstract_state(self._status).get_value()),
                                       {self.abstract_state_ticket(self._status)})

    def looks(self, context) -> tuple[float, ...]:
        """When the servo looked through the wrist camera (simulated seconds), in this system's `context`."""
        return context.get_abstract_state(self._looks).get_value()

    def _poses(self, context):
        x = self._state.Eval(context)
        q = self._plant.GetPositions(self._plant_context)
        q[self._rows] = x[:len(BAXTER_JOINTS)]
        self._plant.SetPositions(self._plant_context, q)
        X_WC = self._plant.GetFrameByName(WRIST_CAMERA_FRAME).CalcPoseInWorld(self._plant_context)
        p_WG = self._plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(self._plant_context).translation()
        return X_WC, p_WG, np.max(np.abs(x[len(BAXTER_JOINTS):]))

    def _update(self, context, state) -> None:
        request = self._request.Eval(context)
        status = context.get_abstract_state(self._status).get_value()
        if request.request_id == 0:
            return
        if request.request_id != status.request_id:
            status = ServoStatus(request.request_id, "servoing")
        elif status.state != "servoing":
            return
        X_WC, p_WG, speed = self._poses(context)
        target_reached = np.linalg.norm(np.asarray(status.target_xy) - p_WG[:2]) < 0.5 * self._settings.tolerance
        if status.correction_id > 0 and not (target_reached and speed < self._settings.still_speed):
            state.get_mutable_abstract_state(self._status).set_value(status)
            return  # still moving to the last correction: look again once the arm is still
        rgb = checked_pixels(self._image.Eval(context), self._camera, "wrist_camera.rgb_image")
        state.get_mutable_abstract_state(self._looks).set_value((*self.looks(context), context.get_time()))
        measured = image_error(rgb, self._camera, X_WC, self._knowledge, p_WG,
                               np.asarray(request.p_W_expected), self._settings.search_radius)
        state.get_mutable_abstract_state(self._status).set_value(self._next(status, p_WG, measured))

    def _next(self, status: ServoStatus, p_WG: np.ndarray, measured) -> ServoStatus:
        if measured is None:
            return ServoStatus(status.request_id, "lost", status.correction_id, status.target_xy,
                               reason=f"no tool within {self._settings.search_radius} m of where it was expected "
                                      f"in the wrist camera's image")
        pixel_error, displacement = measured
        error = float(np.linalg.norm(displacement))
        pixels = (float(pixel_error[0]), float(pixel_error[1]))
        if error < self._settings.tolerance:
            return ServoStatus(status.request_id, "centred", status.correction_id, status.target_xy, error, pixels)
        if status.correction_id >= self._settings.max_corrections:
            return ServoStatus(status.request_id, "lost", status.correction_id, status.target_xy, error, pixels,
                               f"not centred after {status.correction_id} corrections (error {error:.4f} m)")
        target = p_WG[:2] + self._settings.gain * displacement
        return ServoStatus(status.request_id, "servoing", status.correction_id + 1,
                           (float(target[0]), float(target[1])), error, pixels)
