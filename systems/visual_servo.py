"""VisualServo: image-based visual servoing of the hand over a tool (section 4.3 and Fig. 2b of the paper).

The error is measured in the wrist camera's image: the pixel of the chosen tool's grasp point against the
pixel straight under the gripper, both on the plane of the tool's top face, and the handle's direction there
against the gripper's (the fingers must close across the handle). Knowing the camera's height over that plane
(from the arm's forward kinematics) turns the pixel error into a displacement in the table plane, and each
correction moves and turns the gripper by a fraction of the errors. The servo looks, then moves, then looks
again once the arm is still, until both errors are under their tolerances; then the hand can descend straight
down to take the tool. The tool may be centimetres from where the global camera saw it, and turned some degrees.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from systems.arm_kinematics import gripper_yaw
from systems.baxter_names import BAXTER_JOINTS, GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.messages import Box2, ServoRequest, ServoStatus, wrap_angle, wrap_half_turn
from systems.perception.camera import CameraModel, checked_pixels, plane_to_pixels
from systems.perception.held_tool import Band, handle_bands
from systems.perception.shapes import Knowledge
from systems.tool_geometry import grasp_point


@dataclass(frozen=True)
class ServoSettings:
    gain: float = 0.8
    tolerance: float = 0.002  # metres in the table plane
    yaw_tolerance: float = 0.02  # radians between the gripper's axis and the handle's
    max_corrections: int = 12
    # The tool must be within this distance of where it was expected, or the servo has lost it.
    search_radius: float = 0.06
    still_speed: float = 0.01  # rad/s: the arm counts as still below this joint speed


@dataclass(frozen=True)
class Measurement:
    """One look's errors: the grasp point's pixel minus the pixel under the gripper, the same in metres in W,
    and the turn (radians) that lays the gripper along the handle, modulo half a turn."""

    pixel_error: np.ndarray
    displacement: np.ndarray
    yaw_error: float


def seen_grasp_point(band: Band, handle_length: float) -> np.ndarray | None:
    """The grasp point of a handle's band (its frame's x toward the back end), in W: measured from the front end when
    it is in view, else from the back end and the handle's length (`handle_length`, 0: unknown); None when neither
    end is in view (the band may be any part of the handle)."""
    box = band.box
    if band.ends_in_view[0]:
        return band.pose.apply(grasp_point(box))
    if band.ends_in_view[1] and handle_length > 0.0:
        return band.pose.apply(grasp_point(Box2(box.x_max - handle_length, box.y_min, box.x_max, box.y_max)))
    return None


def image_error(rgb: np.ndarray, camera: CameraModel, X_WC, knowledge: Knowledge, p_WG: np.ndarray, yaw_WG: float,
                expected_xy: np.ndarray, expected_yaw: float, search_radius: float,
                handle_length: float = 0.0) -> Measurement | None:
    """The errors of the handle whose grasp point is nearest `expected_xy` in the wrist image, on the plane of the
    handles' top faces (the plane's known depth under the camera scales the pixels to metres); each handle's front
    end, which the grasp point is measured from (seen_grasp_point), is the end away from `expected_yaw` (the tool's
    yaw, from the global view); `yaw_WG` is the gripper's yaw. None when no handle is near enough."""
    z = knowledge.table_z + knowledge.tool_thickness
    bands = [band.facing(expected_yaw) for band in handle_bands(rgb, camera, X_WC, knowledge, z)]
    seen = [(seen_grasp_point(band, handle_length), band) for band in bands]
    seen = [(p, band) for p, band in seen if p is not None and np.linalg.norm(p - expected_xy) <= search_radius]
    if not seen:
        return None
    grasp_xy, band = min(seen, key=lambda found: np.linalg.norm(found[0] - expected_xy))
    grasp_pixel, under_gripper_pixel = plane_to_pixels(np.vstack([grasp_xy, p_WG[:2]]), z, camera, X_WC)
    return Measurement(grasp_pixel - under_gripper_pixel, grasp_xy - p_WG[:2],
                       wrap_half_turn(band.pose.yaw - yaw_WG))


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
        X_WG = self._plant.GetFrameByName(GRIPPER_FRAME).CalcPoseInWorld(self._plant_context)
        return X_WC, X_WG.translation(), gripper_yaw(X_WG.rotation()), np.max(np.abs(x[len(BAXTER_JOINTS):]))

    def _update(self, context, state) -> None:
        request = self._request.Eval(context)
        status = context.get_abstract_state(self._status).get_value()
        if request.request_id == 0:
            return
        if request.request_id != status.request_id:
            status = ServoStatus(request.request_id, "servoing")
        elif status.state != "servoing":
            return
        X_WC, p_WG, yaw, speed = self._poses(context)
        settings = self._settings
        target_reached = (np.linalg.norm(np.asarray(status.target_xy) - p_WG[:2]) < 0.5 * settings.tolerance
                          and abs(wrap_angle(status.target_yaw - yaw)) < 0.5 * settings.yaw_tolerance)
        if status.correction_id > 0 and not (target_reached and speed < settings.still_speed):
            state.get_mutable_abstract_state(self._status).set_value(status)
            return  # still moving to the last correction: look again once the arm is still
        rgb = checked_pixels(self._image.Eval(context), self._camera, "wrist_camera.rgb_image")
        state.get_mutable_abstract_state(self._looks).set_value((*self.looks(context), context.get_time()))
        measured = image_error(rgb, self._camera, X_WC, self._knowledge, p_WG, yaw, np.asarray(request.p_W_expected),
                               request.yaw_expected, settings.search_radius, request.handle_length)
        state.get_mutable_abstract_state(self._status).set_value(self._next(status, p_WG, yaw, measured))

    def _next(self, status: ServoStatus, p_WG: np.ndarray, yaw: float, measured: Measurement | None) -> ServoStatus:
        settings = self._settings
        if measured is None:
            return ServoStatus(status.request_id, "lost", status.correction_id, status.target_xy,
                               reason=f"no tool within {settings.search_radius} m of where it was expected "
                                      f"in the wrist camera's image", target_yaw=status.target_yaw)
        error = float(np.linalg.norm(measured.displacement))
        pixels = (float(measured.pixel_error[0]), float(measured.pixel_error[1]))
        errors = dict(error=error, pixel_error=pixels, yaw_error=measured.yaw_error)
        if error < settings.tolerance and abs(measured.yaw_error) < settings.yaw_tolerance:
            return ServoStatus(status.request_id, "centred", status.correction_id, status.target_xy,
                               target_yaw=status.target_yaw, **errors)
        if status.correction_id >= settings.max_corrections:
            return ServoStatus(status.request_id, "lost", status.correction_id, status.target_xy,
                               reason=f"not centred after {status.correction_id} corrections (error {error:.4f} m, "
                                      f"{np.degrees(measured.yaw_error):.1f} degrees)",
                               target_yaw=status.target_yaw, **errors)
        target = p_WG[:2] + settings.gain * measured.displacement
        return ServoStatus(status.request_id, "servoing", status.correction_id + 1,
                           (float(target[0]), float(target[1])), target_yaw=yaw + settings.gain * measured.yaw_error,
                           **errors)
