"""The record (PrimitiveStates, the paper's /pri_states): detections become objects with ids that stay the same
from one look to the next.

The cube is `cube`, the tube `tube`, the reach task's wall and zone `wall` and `zone`; tools are `tool_1`, `tool_2`,
... and unknown shapes `unknown_1`, ..., each numbered when first seen (from the robot's left to its right, then
front to back) and matched by place from one look to the next. A tool keeps its frame (docs/conventions.md, "Tool
frame"): one whose hooks name its back end is seen so in every look, whatever its yaw; one whose hooks name no end
(a stick, a middle hook), and a tool whose hooks are hidden, keeps the end its last estimate had. An object the
cameras do not see keeps its last place (the arm hides it, or the tool is in the tube). A silhouette of no known
shape that covers a known object is that object joined to another or partly hidden (a tool in the tube, a tool
pushed against another), not a new object. A fixture (the tube, the wall, the zone: what no action moves) seen
further than MATCH_DISTANCE from where the record has it is something else taken for it (the white gripper over
the hidden wall, seen as a strip of the wall's size), and is left out.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydrake.math import RigidTransform

from systems.baxter_names import FINGERTIP_OVERLAP
from systems.messages import Box2, DetectedObject, Hook, Pose2, PrimitiveStates, wrap_angle
from systems.perception.camera import CameraModel
from systems.perception.contours import pixels_of
from systems.perception.detection import View, brightness, detect_objects
from systems.perception.held_tool import (
    GRIP_TOLERANCE,
    Grasp,
    follow_grasp,
    gripper_frame,
    handle_bands,
    held_handle,
    held_top_z,
)
from systems.perception.shapes import Detection, Knowledge, hook_end, hook_order, hooked_end
from systems.polygons import convex_distance

MATCH_DISTANCE = 0.08  # a detection whose centre is within this of an object of the last record is that object
MIN_BRIGHTNESS = 60.0  # median grey level below which an image is too dark to be trusted
NUMBERED = ("tool", "unknown")  # the kinds whose ids are numbered
UNMOVED = ("tube", "wall", "zone")  # the fixtures: the kinds no action moves


def turned(detection):
    """The same tool (a Detection or a DetectedObject) with its frame turned by half a turn: its back end is the
    other end."""
    def flip(box: Box2) -> Box2:
        return Box2(-box.x_max, -box.y_max, -box.x_min, -box.y_min)

    handle = flip(detection.handle)
    hooks = hook_order(Hook(flip(h.box), hook_end(handle, -h.box.center[0]), "right" if h.side == "left" else "left")
                       for h in detection.hooks)
    return dataclasses.replace(detection, pose=detection.pose.compose(Pose2(0.0, 0.0, math.pi)),
                               extent=flip(detection.extent), handle=handle, hooks=hooks)


def facing(detection: Detection, last: DetectedObject) -> Detection:
    """A tool's detection in its frame (docs/conventions.md, "Tool frame"): as seen where its hooks name its back
    end (`hooked_end`), else the frame closest to the tool's last estimate."""
    if detection.kind == "tool" and not hooked_end(detection.handle, [h.box for h in detection.hooks]) \
            and abs(wrap_angle(detection.pose.yaw - last.pose.yaw)) > math.pi / 2:
        return turned(detection)
    return detection


def _center(o) -> tuple[float, float]:
    return tuple(o.pose.apply(o.extent.center))


def assign_ids(previous: tuple[DetectedObject, ...], view: View) -> list[tuple[Detection, str]]:
    """Every detection of a view with its id (the module's doc): a tool or an unknown shape takes the id of the
    nearest object of its kind in the last record within MATCH_DISTANCE, or else a new number; a fixture further
    than that from where the last record has it is none."""
    labelled = [(d, d.kind) for d in view.detections if d.kind not in NUMBERED and not _elsewhere(d, previous)]
    for kind in NUMBERED:
        found = view.of_kind(kind)
        known = [o for o in previous if o.kind == kind]
        pairs = sorted((math.dist(_center(d), _center(o)), k, o.id) for k, d in enumerate(found) for o in known)
        ids: dict[int, str] = {}
        for distance, k, object_id in pairs:
            if distance < MATCH_DISTANCE and k not in ids and object_id not in ids.values():
                ids[k] = object_id
        number = max((_number(o.id) for o in known), default=0)
        for k in sorted(set(range(len(found))) - set(ids), key=lambda k: (-_center(found[k])[1],
                                                                         _center(found[k])[0])):
            number += 1
            ids[k] = f"{kind}_{number}"
        labelled += [(found[k], ids[k]) for k in range(len(found))]
    return labelled


def _elsewhere(detection: Detection, previous: tuple[DetectedObject, ...]) -> bool:
    """A fixture detected MATCH_DISTANCE or further from where the last record has it."""
    return detection.kind in UNMOVED and any(o.id == detection.kind and math.dist(_center(detection), _center(o))
                                              >= MATCH_DISTANCE for o in previous)


def _number(object_id: str) -> int:
    suffix = object_id.rsplit("_", 1)[-1]
    return int(suffix) if suffix.isdigit() else 0


def _covers_known(detection: Detection, objects) -> bool:
    corners = detection.corners()
    return any(o.kind != "unknown" and convex_distance(corners, o.corners()) == 0.0 for o in objects)


def merged_objects(previous: tuple[DetectedObject, ...], view: View, keep: str | None = None) -> tuple[
        DetectedObject, ...]:
    """The objects of the last record updated with what a view shows (ids by `assign_ids`). The tool `keep` (the
    one in the gripper) is left as it is."""
    by_id = {o.id: o for o in previous}
    for detection, object_id in assign_ids(previous, view):
        if object_id == keep:
            continue
        if detection.kind == "unknown" and _covers_known(detection, by_id.values()):
            continue
        if object_id in by_id:
            detection = facing(detection, by_id[object_id])
        by_id[object_id] = detection.to_object(object_id)
    return tuple(sorted(by_id.values(), key=_record_order))


def _record_order(o: DetectedObject):
    """Cube, tube, wall, zone, tools by number, unknown shapes by number."""
    return (("cube", "tube", "wall", "zone", "tool", "unknown").index(o.kind), _number(o.id), o.id)


def world_record(previous: PrimitiveStates, view: View, time: float, grasp: Grasp | None = None,
                 required: tuple[str, ...] = ("tube", "cube")) -> PrimitiveStates:
    """The record after a look of the global camera, or a flagged empty one when the image cannot be trusted: too
    dark, or (before anything is known) without one of the `required` objects the scene has (Knowledge.kinds: the
    tube and the cube; or the reach task's zone, wall and cube). The tool of the `grasp` (the one in the gripper)
    is left where the grasp has it."""
    if view.brightness < MIN_BRIGHTNESS:
        return PrimitiveStates(time, valid=False, reason=f"too dark: the global camera's image has a median grey "
                                                         f"level of {view.brightness:.0f}, below {MIN_BRIGHTNESS:.0f}")
    if not previous.valid:
        missing = [kind for kind in required if not view.of_kind(kind)]
        if missing:
            return PrimitiveStates(time, valid=False, reason=f"no {' and no '.join(missing)} found in the global "
                                                             f"camera's image")
    held = grasp.tool_id if grasp is not None else None
    objects = merged_objects(previous.objects if previous.valid else (), view, keep=held)
    if held not in {o.id for o in objects}:
        return PrimitiveStates(time, objects)
    return PrimitiveStates(time, objects, held_tool=held, held_grasp=grasp.end)


def wrist_record(previous: PrimitiveStates, grasp: Grasp | None, rgb: np.ndarray, camera: CameraModel,
                 X_WC: RigidTransform, X_WG: RigidTransform, opening: float, knowledge: Knowledge,
                 time: float) -> tuple[PrimitiveStates, Grasp | None]:
    """The record and the grasp after a look of the wrist camera (posed at X_WC, the gripper at X_WG, the fingers'
    joints `opening` apart): objects it sees whole replace what the global camera gave, and the tool in the gripper
    goes where the gripper takes it (systems/perception/held_tool.py). The search for a held handle runs only while
    the fingers are as far apart as some tool's handle is wide."""
    objects = previous.objects
    band = None
    gripper = gripper_frame(X_WG)
    seen = pixels_of(rgb)  # its grey levels and edges, found once for both searches
    if brightness(seen.grey) >= MIN_BRIGHTNESS:
        view = detect_objects(seen, camera, X_WC, knowledge, with_unknown=False)
        objects = merged_objects(objects, view, keep=grasp.tool_id if grasp is not None else None)
        gap = opening - FINGERTIP_OVERLAP
        if any(abs(gap - o.handle.width_y) < GRIP_TOLERANCE for o in objects if o.kind == "tool"):
            top = held_top_z(X_WG.translation(), knowledge)
            band = held_handle(handle_bands(seen, camera, X_WC, knowledge, top), gripper)
    record = PrimitiveStates(time, objects)
    return _with_grasp(record, follow_grasp(record, grasp, band, gripper, opening), gripper)


def carried_record(previous: PrimitiveStates, grasp: Grasp, X_WG: RigidTransform, opening: float,
                   time: float) -> tuple[PrimitiveStates, Grasp | None]:
    """The record and the grasp between two looks of the wrist camera, while a tool is held: the tool goes where
    the gripper takes it (its frame fixed to the gripper's), until the fingers open."""
    gripper = gripper_frame(X_WG)
    record = PrimitiveStates(time, previous.objects)
    return _with_grasp(record, follow_grasp(record, grasp, None, gripper, opening), gripper)


def _with_grasp(record: PrimitiveStates, grasp: Grasp | None, gripper: Pose2) -> tuple[PrimitiveStates,
                                                                                      Grasp | None]:
    """The record with the tool of the grasp where the gripper holds it, and the grasp."""
    if grasp is None:
        return record, None
    tool = dataclasses.replace(record.by_id(grasp.tool_id), pose=gripper.compose(grasp.X_GT))
    objects = tuple(tool if o.id == tool.id else o for o in record.objects)
    return PrimitiveStates(record.time, objects, held_tool=tool.id, held_grasp=grasp.end), grasp
