"""VisualServo: image-based visual servoing of the hand over a tool (section 4.3 and Fig. 2b of the paper).

The error is measured in the wrist camera's image: the pixel of the chosen tool's grasp point against the
pixel straight under the gripper, both on the plane of the tool's top face. Knowing the camera's height over
that plane (from the arm's forward kinematics) turns the pixel error into a displacement in the table plane,
and each correction moves the gripper by a fraction of it. The servo looks, then moves, then looks again once
the arm is still, until the error is under the tolerance; then the hand can descend straight down to take
the tool. The tool may be centimetres from where the global camera saw it.
"""

from dataclasses import dataclass

import cv2
import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from systems.baxter_names import BAXTER_JOINTS, GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.messages import Box2, ServoRequest, ServoStatus
from systems.perception import (
    MIN_CONTOUR_PIXELS,
    TOOL_HANDLE_WIDTH,
    CameraModel,
    Knowledge,
    checked_rgb,
    edge_map,
    find_contours,
    footprint_of,
    grey_of,
    plane_to_pixels,
    split_tool,
)
from systems.tool_geometry import grasp_point

FRONT_END_MARGIN = 5  # pixels: a band's front end this close to the image's border may be cut by it


@dataclass(frozen=True)
class ServoSettings:
    gain: float = 0.8
    tolerance: float = 0.002  # metres in the table plane
    max_corrections: int = 12
    # The tool must be within this distance of where it was expected, or the servo has lost it.
    search_radius: float = 0.06
    still_speed: float = 0.01  # rad/s: the arm counts as still below this joint speed


def handle_bands(rgb: np.ndarray, camera: CameraModel, X_WC, top_z: float) -> list[Box2]:
    """The handles the wrist camera sees from above, as far as it sees them: thin bands along x in the plane of
    the handles' top faces, whose front end (-x) is in view. The gripper's body hides the part of a handle
    beyond it, and the image's border may cut a band, so only the front end of a band is trusted."""
    edges = edge_map(grey_of(rgb))
    edges[[0, -1], :] = 255  # the border closes a band that runs out of view
    edges[:, [0, -1]] = 255
    contours = find_contours(edges)
    bands = []
    for i, points in enumerate(contours.points):
        if not contours.is_hole(i) or cv2.contourArea(points) < MIN_CONTOUR_PIXELS:
            continue
        footprint = footprint_of(contours.boundary(i), camera, X_WC, top_z, top_z)
        parts = split_tool(footprint) if footprint is not None else None
        if parts is None:
            continue
        band = parts.handle
        front = plane_to_pixels([band.x_min, band.center[1]], top_z, camera, X_WC)[0]
        in_view = FRONT_END_MARGIN <= front[0] <= camera.width - FRONT_END_MARGIN and \
            FRONT_END_MARGIN <= front[1] <= camera.height - FRONT_END_MARGIN
        if TOOL_HANDLE_WIDTH[0] <= band.width_y <= TOOL_HANDLE_WIDTH[1] and band.width_x > 2 * band.width_y \
                and in_view:
            bands.append(band)
    return bands


def image_error(rgb: np.ndarray, camera: CameraModel, X_WC, knowledge: Knowledge, p_WG: np.ndarray,
                expected_xy: np.ndarray, search_radius: float):
    """(pixel error, displacement): the pixel of the grasp point of the handle nearest `expected_xy` in the
    wrist image minus the pixel straight under the gripper, both on the plane of the handles' top faces, and
    the same error in metres in W (the plane's known depth under the camera scales it). None when no handle
    is near enough."""
    z = knowledge.table_z + knowledge.tool_thickness
    points = [np.array(grasp_point(band)) for band in handle_bands(rgb, camera, X_WC, z)]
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
        self.DeclarePeriodicUnrestrictedUpdateEvent(1.0 / rate, 0.0, self._update)
        self.DeclareAbstractOutputPort("servo_status", lambda: AbstractValue.Make(ServoStatus()),
                                       lambda context, output: output.set_value(
                                           context.get_abstract_state(self._status).get_value()),
                                       {self.abstract_state_ticket(self._status)})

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
        rgb = checked_rgb(self._image.Eval(context), self._camera, "wrist_camera.rgb_image")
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
