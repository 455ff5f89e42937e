"""Algorithm 1 on one image: every cube, tube, tool and unknown shape it shows wholly, in the table plane of W.

Per silhouette (systems/perception/contours.py): the tube is a silhouette with its floor as the largest region in
it; a tool a silhouette whose footprint is a tool's shape; the cube is found by its top face alone, a region in a
silhouette (on the table, or in the tube's, standing on its floor), as its side faces run into the dark faces of
the tube's walls; what is left, and is not the cube's own silhouette, is an unknown shape. Each footprint is found
in the object's own frame (systems/perception/footprints.py) and classified (systems/perception/shapes.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from pydrake.math import RigidTransform

from systems.messages import Pose2, wrap_angle
from systems.perception.camera import CameraModel, pixel_size, pixels_to_plane
from systems.perception.contours import Silhouette, edge_map, find_contours, grey_of, silhouettes
from systems.perception.footprints import footprint_of, object_frame
from systems.perception.shapes import (
    CUBE_SIZE_RATIO,
    TOOL_LENGTH,
    Detection,
    Knowledge,
    classify_cube,
    classify_tool,
    classify_tube,
    cube_behind_walls,
    cube_detection,
    tool_detection,
    tube_detection,
    unknown_detection,
)

CUBE_CLEANING = 0.3  # a cube's face is cleaned of details narrower than this part of its side
SQUARE_TO_TUBE = math.radians(5.0)
OUTLINE_TOLERANCE = 1.5  # pixels: an outline's straight runs, for the object's frame


@dataclass(frozen=True)
class View:
    """What one image shows: its detections and its median grey level (0..255)."""

    detections: tuple[Detection, ...]
    brightness: float

    def of_kind(self, kind: str) -> tuple[Detection, ...]:
        return tuple(d for d in self.detections if d.kind == kind)


@dataclass(frozen=True)
class Look:
    """What a look through a camera needs besides the image: the camera, its pose, what is known of the scene."""

    camera: CameraModel
    X_WC: RigidTransform
    knowledge: Knowledge

    def on_plane(self, points: np.ndarray, z: float) -> np.ndarray | None:
        """Pixels on the plane at height z (None if some ray misses it)."""
        xy = pixels_to_plane(points, self.camera, self.X_WC, z)
        return None if np.isnan(xy).any() else xy

    def frame(self, outline: np.ndarray, z: float) -> Pose2:
        """The frame of an object whose outline on the plane at height z is `outline`."""
        return object_frame(outline, OUTLINE_TOLERANCE * pixel_size(self.camera, self.X_WC, z))


def detect_objects(rgb: np.ndarray, camera: CameraModel, X_WC: RigidTransform, knowledge: Knowledge,
                   with_unknown: bool = True) -> View:
    """Algorithm 1 on one image (the module's doc); unknown shapes only `with_unknown`. Objects cut by the
    image's border are left out."""
    grey = grey_of(rgb)
    edges = edge_map(grey)
    look = Look(camera, X_WC, knowledge)
    tubes, tools, others = [], [], []
    for silhouette in silhouettes(find_contours(edges), edges):
        boundary = silhouette.boundary()
        outline = look.on_plane(boundary, knowledge.table_z)
        if outline is None:
            continue
        if (tube := _tube_of(silhouette, boundary, outline, look)) is not None:
            tubes.append((silhouette, tube))
        elif (tool := _tool_of(boundary, outline, look)) is not None:
            tools.append(tool)
        else:
            others.append((silhouette, boundary, outline))
    # One tube and one cube in the scene: the likeliest of each.
    tube = max(tubes, key=lambda t: t[1].features.area, default=None)
    cubes = []
    for silhouette, inside in ([tube] if tube else []) + [(s, None) for s, _, _ in others]:
        for face in silhouette.faces():
            if (cube := _cube_of(silhouette.contours.boundary(face), inside, look)) is not None:
                cubes.append((silhouette, cube))
    size = knowledge.cube_size
    cube = min(cubes, key=lambda c: abs(c[1].extent.width_x - size) + abs(c[1].extent.width_y - size), default=None)
    detections = tools + ([cube[1]] if cube else []) + ([tube[1]] if tube else [])
    if with_unknown:
        for silhouette, boundary, outline in others:
            if cube is None or silhouette is not cube[0]:
                unknown = _unknown_of(boundary, outline, look)
                if unknown is not None:
                    detections.append(unknown)
    return View(tuple(detections), brightness(grey))


def brightness(grey: np.ndarray) -> float:
    """The median grey level of an image (of every fourth pixel each way: as good, and cheaper)."""
    return float(np.median(grey[::4, ::4]))


def spans(outline: np.ndarray) -> tuple[float, float]:
    """The longer and the shorter side of an outline's minimum-area rectangle."""
    _, (w, h), _ = cv2.minAreaRect(outline.astype(np.float32))
    return max(w, h), min(w, h)


def _tube_of(silhouette: Silhouette, boundary: np.ndarray, outline: np.ndarray, look: Look) -> Detection | None:
    """The tube, if the silhouette is its; its free space is the floor seen between its walls."""
    contours, knowledge = silhouette.contours, look.knowledge
    holes = contours.children(silhouette.index)
    floor = max(holes, key=contours.area, default=None)
    if floor is None or contours.area(floor) < 0.3 * contours.area(silhouette.index):
        return None
    if knowledge.tube_size is not None:
        # On the table's plane the silhouette is larger than the tube by the walls' lean, a few centimetres.
        (length, width), (longer, shorter) = knowledge.tube_size, spans(outline)
        if not (length - 0.03 <= longer <= length + 0.08 and width - 0.03 <= shorter <= width + 0.08):
            return None
    frame = look.frame(outline, knowledge.table_z)
    footprint = footprint_of(boundary, look.camera, look.X_WC, knowledge.table_z, knowledge.tube_top_z, frame)
    features = classify_tube(footprint, knowledge) if footprint is not None else None
    if features is None:
        return None
    inner = footprint_of(contours.boundary(floor), look.camera, look.X_WC, knowledge.tube_floor_z,
                         knowledge.tube_top_z, frame, combine="outer")
    outer, free = footprint.box(), inner.box() if inner is not None else None
    if free is None:
        return None
    return tube_detection(outer, free, frame, features)


def _tool_of(boundary: np.ndarray, outline: np.ndarray, look: Look) -> Detection | None:
    longer, shorter = spans(outline)
    if not (0.5 * TOOL_LENGTH[0] <= longer <= 1.2 * TOOL_LENGTH[1] and shorter <= TOOL_LENGTH[1]):
        return None
    knowledge = look.knowledge
    top = knowledge.table_z + knowledge.tool_thickness
    footprint = footprint_of(boundary, look.camera, look.X_WC, knowledge.table_z, top,
                             look.frame(outline, knowledge.table_z))
    tool = classify_tool(footprint) if footprint is not None else None
    if tool is None:
        return None
    parts, features = tool
    return tool_detection(parts, footprint.frame, features)


def _cube_of(face: np.ndarray, tube: Detection | None, look: Look) -> Detection | None:
    """The cube, if the region `face` is its top face; in the tube (`tube`, whose silhouette holds the face) it
    stands on the tube's floor and the walls may hide a strip of it. There, seen square to the tube (within
    SQUARE_TO_TUBE), it is square to the tube: it lies on the tube's flat floor against a wall, and the tube's long
    walls give its direction far better than the cube's small top face, whose sides run into the walls' dark faces
    and shaded sides."""
    knowledge = look.knowledge
    top = (knowledge.tube_floor_z if tube is not None else knowledge.table_z) + knowledge.cube_size
    outline = look.on_plane(face, top)
    if outline is None:
        return None
    low, high = 0.8 * CUBE_SIZE_RATIO[0] * knowledge.cube_size, 1.2 * CUBE_SIZE_RATIO[1] * knowledge.cube_size
    if not all(low <= span <= high for span in spans(outline)):
        return None
    frame = look.frame(outline, top)
    if tube is not None:
        # The cube's axes named as the tube's: x along the tube's axis.
        turns = round(wrap_angle(tube.pose.yaw - frame.yaw) / (math.pi / 2))
        yaw = wrap_angle(frame.yaw + turns * math.pi / 2)
        if abs(wrap_angle(yaw - tube.pose.yaw)) < SQUARE_TO_TUBE:
            yaw = tube.pose.yaw
        frame = Pose2(frame.x, frame.y, yaw)
    footprint = footprint_of(face, look.camera, look.X_WC, top, top, frame,
                             cleaning=CUBE_CLEANING * knowledge.cube_size)
    features = classify_cube(footprint, knowledge) if footprint is not None else None
    if features is None:
        return None
    box = footprint.box()
    if tube is not None:
        box = cube_behind_walls(box, frame, tube, look.X_WC.translation(), knowledge)
    return cube_detection(box, frame, features)


def _unknown_of(boundary: np.ndarray, outline: np.ndarray, look: Look) -> Detection | None:
    """An unknown shape, taken to be as flat as the tools (its height is not known)."""
    knowledge = look.knowledge
    footprint = footprint_of(boundary, look.camera, look.X_WC, knowledge.table_z,
                             knowledge.table_z + knowledge.tool_thickness, look.frame(outline, knowledge.table_z))
    return unknown_detection(footprint, knowledge) if footprint is not None else None
