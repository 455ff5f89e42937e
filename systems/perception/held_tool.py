"""Handles seen by the wrist camera, and the tool in the gripper.

From the wrist camera, close above, a handle is seen by its top face: a band as wide as a handle, in the plane of
the handles' top faces, as far as the camera sees it (the gripper hides the part beyond it, the image's first
rows, CameraModel.hidden_top; the image's border may cut it). The visual servo aims at a band's front end (or, when
the gripper hides it, at the back end less the handle's length); the tool in the gripper is the band between the
fingers, along the gripper's axis.

A grasp begins when the fingers close on a tool of the record whose handle the wrist camera sees between them,
and lasts while the fingers stay closed on that handle's width. The tool's frame, the record's when the grasp began
(its shape's, docs/conventions.md "Tool frame"), is then fixed to the gripper (the tool moves with it): its place
relative to the gripper, `X_GT`, is corrected by each look at the band (its direction and its centre line; along
it, where the band shows the handle's end), never chosen anew, so the tool's frame stays on the physical tool, its
ends named as they were, while the gripper turns it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from systems.baxter_names import FINGERTIP_OVERLAP
from systems.messages import Box2, Immutable, Pose2, PrimitiveStates, wrap_angle
from systems.perception.camera import CameraModel, Rays
from systems.perception.contours import MIN_CONTOUR_PIXELS, Pixels, boundaries, find_contours, pixels_of
from systems.perception.detection import Look
from systems.perception.footprints import footprints_of
from systems.perception.shapes import ALONG_Y, TOOL_HANDLE_WIDTH, Knowledge, split_tools
from systems.tool_geometry import grasp_height

GRIP_TOLERANCE = 0.004  # the fingers hold a handle when their gap is its width within this
HELD_REACH = 0.06  # the band of a held handle starts within this of the gripper, where the gripper's body ends
HELD_ALIGNMENT = math.radians(20.0)  # a held handle runs along the gripper's axis within this
GRASP_REACH = 0.06  # a grasp takes the tool of the record whose handle is within this of the gripper
END_MARGIN = 5  # pixels: a band's end this close to the image's border may be cut by it


@dataclass(frozen=True)
class Band:
    """A handle's top face as the wrist camera sees it: its frame (x along the band, yaw in (-pi/2, pi/2]), its
    box in that frame, and whether each end (-x, +x) is in view rather than cut by the image's border or the rows
    the gripper hides."""

    pose: Pose2
    box: Box2
    ends_in_view: tuple[bool, bool]

    def facing(self, yaw: float) -> Band:
        """The same band with its frame's x the way nearest `yaw` (turned by half a turn if need be)."""
        if abs(wrap_angle(self.pose.yaw - yaw)) <= math.pi / 2:
            return self
        box = self.box
        return Band(self.pose.compose(Pose2(0.0, 0.0, math.pi)), Box2(-box.x_max, -box.y_max, -box.x_min, -box.y_min),
                    self.ends_in_view[::-1])


def handle_bands(image: np.ndarray | Pixels, camera: CameraModel, X_WC: RigidTransform, knowledge: Knowledge,
                 top_z: float) -> list[Band]:
    """The handles the wrist camera sees from above, in the plane of the handles' top faces at height top_z: the
    regions of the image (its RGB(A) pixels or its Pixels) that are long bands of a handle's width."""
    edges = pixels_of(image).edges.copy()
    # The image's border and the rows the gripper hides close a band that runs out of view (and the gripper, dark
    # as a shadow, is no region of its own).
    edges[[0, -1], :] = 255
    edges[:, [0, -1]] = 255
    edges[:camera.hidden_top + 1] = 255
    contours = find_contours(edges)
    look = Look(camera, X_WC, knowledge)
    regions = [i for i in range(len(contours.points)) if contours.is_hole(i) and contours.area(i) >= MIN_CONTOUR_PIXELS]
    polygons = [look.rays(polygon) for polygon in boundaries([contours.points[i] for i in regions],
                                                            [True] * len(regions))]
    # The regions as wide as a handle, their footprints found and split all at once.
    wide = []
    for rays, found in zip(polygons, look.frames([contours.points[i] for i in regions], polygons, top_z),
                           strict=True):
        if found is not None:
            frame, _, width = found
            # Any region as wide as a handle: a tool seen with a hook beside the handle's end in view (a T's
            # crossbar) is no long band as a whole; its handle, split off, is.
            if width >= 0.5 * TOOL_HANDLE_WIDTH[0]:
                wide.append((rays, frame))
    bands = _bands_of(wide, look, top_z)
    # A region whose longer side is not its handle's (the stub of a handle close under the camera, and the whole
    # crossbar of a T at its end) has its frame across the handle: split again a quarter turn round.
    across = [(rays, frame.compose(Pose2(0.0, 0.0, math.pi / 2)))
              for (rays, frame), band in zip(wide, bands, strict=True) if band is None]
    return [band for band in bands + _bands_of(across, look, top_z) if band is not None]


def _bands_of(regions: list[tuple[Rays, Pose2]], look: Look, top_z: float) -> list[Band | None]:
    """The band of each region (its rays and frame) whose footprint in that frame splits into a handle as wide as
    a handle, and more than twice as long as wide (None where it does not)."""
    camera = look.projector.camera
    footprints = footprints_of([rays for rays, _ in regions], top_z, top_z, [frame for _, frame in regions])
    splits = iter(split_tools([footprint for footprint in footprints if footprint is not None]))
    bands = []
    for footprint in footprints:
        parts = next(splits) if footprint is not None else None
        handle = parts.handle if parts is not None else None
        if handle is None or not (TOOL_HANDLE_WIDTH[0] <= handle.width_y <= TOOL_HANDLE_WIDTH[1]
                                  and handle.width_x > 2 * handle.width_y):
            bands.append(None)
            continue
        x, y = handle.center
        turn = not -math.pi / 2 + ALONG_Y < wrap_angle(footprint.frame.yaw) <= math.pi / 2 + ALONG_Y
        pose = footprint.frame.compose(Pose2(x, y, math.pi if turn else 0.0))
        half_l, half_w = handle.width_x / 2, handle.width_y / 2
        ends_and_sides = look.projector.to_pixels(
            pose.apply([[-half_l, 0.0], [half_l, 0.0], [0.0, -half_w], [0.0, half_w]]), top_z)
        in_view = tuple(bool(END_MARGIN <= u <= camera.width - END_MARGIN
                             and camera.hidden_top + END_MARGIN <= v <= camera.height - END_MARGIN)
                        for u, v in ends_and_sides)
        # A side cut by the image's border leaves the width unmeasured: the region's handle is not this one.
        bands.append(Band(pose, Box2(-half_l, -half_w, half_l, half_w), in_view[:2]) if all(in_view[2:]) else None)
    return bands


def gripper_frame(X_WG: RigidTransform) -> Pose2:
    """The gripper's frame in the table plane: at the gripper frame's origin, x along the gripper's x axis, the
    axis a held handle runs along (the fingers close across it, along the gripper's y)."""
    R = X_WG.rotation().matrix()
    p = X_WG.translation()
    return Pose2(float(p[0]), float(p[1]), math.atan2(R[1, 0], R[0, 0]))


def held_handle(bands: list[Band], X_WG: Pose2) -> Band | None:
    """The band between the fingers: along the gripper's axis, under the gripper, and starting within HELD_REACH
    of it (the gripper's body hides the rest); the longest if there are several."""
    best = None
    for band in bands:
        x, y = band.pose.inverse().apply((X_WG.x, X_WG.y))
        along = abs(wrap_angle(2 * (band.pose.yaw - X_WG.yaw))) / 2  # the angle between the two axes, in [0, pi/2]
        near_end = min(abs(x - band.box.x_min), abs(x - band.box.x_max))
        if along < HELD_ALIGNMENT and abs(y) < band.box.width_y / 2 and near_end < HELD_REACH:
            if best is None or band.box.width_x > best.box.width_x:
                best = band
    return best


@dataclass(frozen=True)
class Grasp(Immutable):
    """The tool in the gripper, and where its frame is in the gripper's (`gripper_frame`): X_GT."""

    tool_id: str
    X_GT: Pose2

    @property
    def end(self) -> int:
        """The grasp (systems/messages.py's GRASPS) the hand holds the tool in: 1 when the gripper is nearer the
        -x end of the tool's frame, 2 when it is nearer the +x end."""
        return 1 if self.X_GT.inverse().x < 0.0 else 2


def follow_grasp(record: PrimitiveStates, grasp: Grasp | None, band: Band | None, X_WG: Pose2,
                 opening: float) -> Grasp | None:
    """The grasp after one look of the wrist camera (the module's doc): `band` is the held handle it shows (None:
    none), X_WG the gripper's frame, `opening` the fingers' joints' opening."""
    gap = opening - FINGERTIP_OVERLAP
    if grasp is not None:
        tool = record.by_id(grasp.tool_id) if grasp.tool_id in {o.id for o in record.objects} else None
        if tool is None or abs(gap - tool.handle.width_y) > GRIP_TOLERANCE:
            return None
    elif band is not None:
        width = band.box.width_y

        def between_fingers(tool) -> bool:
            """The gripper over the tool's handle, as far as the record knows where the tool is: the global
            camera's last look may be some centimetres off (the visual servo found the tool where it is)."""
            x, y = tool.pose.inverse().apply((X_WG.x, X_WG.y))
            return tool.handle.x_min - GRASP_REACH < x < tool.handle.x_max + GRASP_REACH and abs(y) < GRASP_REACH

        tools = [o for o in record.of_kind("tool") if abs(o.handle.width_y - width) < GRIP_TOLERANCE
                 and abs(gap - width) < GRIP_TOLERANCE and between_fingers(o)]
        if not tools:
            return None
        tool = min(tools, key=lambda o: abs(o.pose.inverse().apply((X_WG.x, X_WG.y))[1]))
        grasp = Grasp(tool.id, X_WG.inverse().compose(tool.pose))
    else:
        return None
    if band is None:
        return grasp
    return Grasp(grasp.tool_id, X_WG.inverse().compose(seen_tool_frame(tool, X_WG.compose(grasp.X_GT), band, X_WG)))


def seen_tool_frame(tool, X_WT: Pose2, band: Band, X_WG: Pose2) -> Pose2:
    """The held tool's frame corrected by its band: the tool's axis and centre line are the band's (its direction
    the one nearest the tool's frame X_WT); along the band, the tool's centre is half the handle's length from the
    band's end away from the gripper if that end is in view (it is the handle's end), else where it was."""
    band = band.facing(X_WT.yaw)
    pose, box, ends = band.pose, band.box, band.ends_in_view
    x_gripper = pose.inverse().apply((X_WG.x, X_WG.y))[0]
    x = float(pose.inverse().apply((X_WT.x, X_WT.y))[0])
    half = tool.handle.width_x / 2
    far_is_back = abs(box.x_max - x_gripper) > abs(box.x_min - x_gripper)
    if far_is_back and ends[1]:
        x = box.x_max - half
    elif not far_is_back and ends[0]:
        x = box.x_min + half
    return pose.compose(Pose2(x, 0.0, 0.0))


def held_top_z(p_WG: np.ndarray, knowledge: Knowledge) -> float:
    """The height of a held handle's top face: the behaviours take a tool with the gripper frame
    tool_geometry.grasp_height above its base."""
    return float(p_WG[2] - grasp_height(knowledge.tool_thickness) + knowledge.tool_thickness)
