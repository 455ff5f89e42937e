"""Algorithm 1 on one image: every cube, tube, tool, wall, zone and unknown shape it shows wholly, in the table
plane of W. The scene's knowledge says which of the tube, the wall and the zone to look for (Knowledge.kinds).

Per silhouette (systems/perception/contours.py): the tube is a silhouette with its floor as the largest region in
it; the zone a flat rectangle of its size; a tool a silhouette whose footprint is a tool's shape; the cube is found
by its top face alone, a region in a silhouette (on the table, in the tube's standing on its floor, or in the wall's
that stands against it), as its side faces run into the dark faces of the tube's walls; so is the wall, the cube
beside it being joined to its silhouette; what is left, and is not the cube's or the wall's own silhouette, is an
unknown shape. Each footprint is found in the object's own frame (systems/perception/footprints.py) and classified
(systems/perception/shapes.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from pydrake.math import RigidTransform

from systems.messages import Pose2, wrap_angle
from systems.perception.camera import CameraModel, Projector, Rays
from systems.perception.contours import (
    MIN_CONTOUR_PIXELS,
    Contours,
    Pixels,
    Silhouette,
    boundaries,
    find_contours,
    pixels_of,
    silhouettes,
    touches_border,
)
from systems.perception.footprints import axis_directions, footprint_of, footprints_of, object_frame, rectangle_frame
from systems.perception.shapes import (
    CUBE_SIZE_RATIO,
    TOOL_LENGTH,
    WALL_HIDDEN,
    WALL_SIZE_TOLERANCE,
    ZONE_SIZE_TOLERANCE,
    Detection,
    Knowledge,
    classify_cube,
    classify_rectangle,
    classify_tools,
    classify_tube,
    cube_against_wall,
    cube_behind_walls,
    cube_detection,
    face_box,
    floor_box,
    rectangle_detection,
    tool_detection,
    tube_box,
    tube_detection,
    unknown_detection,
    wall_box,
    wall_sized,
)

CUBE_CLEANING = 0.3  # a cube's face is cleaned of details narrower than this part of its side
SQUARE_TO_TUBE = math.radians(5.0)
TABLE_EDGE_REACH = 4  # pixels: an object joined to the table's edge has its outline this near it


@dataclass(frozen=True)
class View:
    """What one image shows: its detections and its median grey level (0..255)."""

    detections: tuple[Detection, ...]
    brightness: float

    def of_kind(self, kind: str) -> tuple[Detection, ...]:
        return tuple(d for d in self.detections if d.kind == kind)


class Look:
    """What a look through a camera needs besides the image: the camera at its pose, what is known of the scene."""

    def __init__(self, camera: CameraModel, X_WC: RigidTransform, knowledge: Knowledge):
        self.projector, self.knowledge = Projector(camera, X_WC), knowledge

    def rays(self, points: np.ndarray) -> Rays:
        return self.projector.rays(points)

    def frames(self, outlines: list[np.ndarray], polygons: list[Rays], z: float) -> list[tuple[Pose2, float, float]
                                                                                         | None]:
        """The frames of objects whose outlines in the image are the contours `outlines` (dense) and the polygons
        the rays `polygons` go through, on the plane at height z; and their lengths and widths (None for one whose
        rays miss the plane). All at once (`axis_directions`)."""
        if not outlines:
            return []
        starts = np.cumsum([0] + [len(points) for points in outlines[:-1]])
        dense = self.projector.rays(np.concatenate(outlines)).at(z)
        missed = np.logical_or.reduceat(np.isnan(dense[:, 0]), starts).tolist()
        return [None if miss or rays.misses(z) else object_frame(alpha, rays.at(z))
                for miss, alpha, rays in zip(missed, axis_directions(dense, starts).tolist(), polygons, strict=True)]

    def table_edge(self, shape: tuple[int, int]) -> np.ndarray:
        """A mask of the image's pixels within TABLE_EDGE_REACH of the table's edge (empty if the table is not
        known, or not wholly in front of the camera)."""
        mask = np.zeros(shape, np.uint8)
        if self.knowledge.table is not None:
            x0, y0, x1, y1 = self.knowledge.table
            corners = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
            p_C = self.projector.X_WC.inverse().multiply(
                np.column_stack([corners, np.full(4, self.knowledge.table_z)]).T)
            if np.all(p_C[2] > 0):
                pixels = self.projector.to_pixels(corners, self.knowledge.table_z)
                cv2.polylines(mask, [np.round(pixels).astype(np.int32)], True, 1, 2 * TABLE_EDGE_REACH + 1)
        return mask.view(bool)

    def plane_area(self, pixels: float, z: float) -> float:
        """About how large an area of `pixels` pixels is on the plane at height z (m^2): a quick test."""
        return pixels * self.projector.pixel_size(z) ** 2

    def plane_sides_within(self, points: np.ndarray, z: float, low: float, high: float) -> bool:
        """Whether the sides of a contour's minimum-area rectangle are, on the plane at height z, about between low
        and high (m): a quick test, before its footprint. The points' extents w and h along the image's axes bound
        the sides first, at less cost: the longer is at least max(w, h) / sqrt(2), the shorter at most sqrt(w h)
        (give or take the rectangle's rounding)."""
        size = self.projector.pixel_size(z)
        _, _, w, h = cv2.boundingRect(points)
        w, h = (w - 1) * size, (h - 1) * size
        if max(w, h) / math.sqrt(2) > high * (1 + 1e-4) or math.sqrt(w * h) < low * (1 - 1e-4):
            return False
        _, sides, _ = cv2.minAreaRect(points)
        return all(low <= side * size <= high for side in sides)


def detect_objects(image: np.ndarray | Pixels, camera: CameraModel, X_WC: RigidTransform, knowledge: Knowledge,
                   with_unknown: bool = True) -> View:
    """Algorithm 1 on one image, its RGB(A) pixels or its Pixels (the module's doc); unknown shapes only
    `with_unknown`. Objects cut by the image's border are left out."""
    seen = pixels_of(image)
    grey, edges = seen.grey, seen.edges
    look = Look(camera, X_WC, knowledge)
    contours = find_contours(edges)
    outlines = silhouettes(contours, edges, lambda: look.table_edge(edges.shape))
    polygons = [look.rays(polygon) for polygon in boundaries([s.points for s in outlines], [False] * len(outlines))]
    height, width = edges.shape
    faces = [face for face in range(len(contours.points))
             if contours.is_hole(face) and contours.area(face) >= MIN_CONTOUR_PIXELS
             and not touches_border(contours.points[face], width, height)]
    frames = look.frames([s.points for s in outlines], polygons, knowledge.table_z)
    # The wall: the face likeliest its top, its direction its silhouette's (every edge of a box's outline, at the
    # top or the base, runs along its sides on the table plane); the silhouette it is in (the cube's too, beside
    # it) is no other object.
    walls = []
    if "wall" in knowledge.kinds:
        directions = {s.index: found[0].yaw for s, found in zip(outlines, frames, strict=True)
                      if found is not None and s.contours is contours}
        walls = [(face, wall) for face in faces
                 if (wall := _wall_of(contours, face, look, directions.get(int(contours.parent[face])))) is not None]
    wall = min(walls, key=lambda w: _misfit(w[1], knowledge.wall_size), default=None)
    tubes, zones, shapes = [], [], []  # shapes: (silhouette, rays, frame, its tool or None), in the silhouettes' order
    for silhouette, rays, found in zip(outlines, polygons, frames, strict=True):
        if found is None or (wall is not None and _holds(silhouette, contours, wall[0])):
            continue
        frame, length, width = found
        if "tube" in knowledge.kinds and (tube := _tube_of(silhouette, rays, frame, length, width, look)) is not None:
            tubes.append((silhouette, tube))
        elif "zone" in knowledge.kinds and (zone := _zone_of(rays, frame, length, width, look)) is not None:
            zones.append(zone)
        else:
            shapes.append((silhouette, rays, frame, _tool_sized(length, width)))
    # The tools among the others, all at once.
    sized = [(rays, frame) for _, rays, frame, tool_sized in shapes if tool_sized]
    found_tools = iter(_tools_of([rays for rays, _ in sized], [frame for _, frame in sized], look))
    shapes = [(silhouette, rays, frame, next(found_tools) if tool_sized else None)
              for silhouette, rays, frame, tool_sized in shapes]
    tools = [tool for *_, tool in shapes if tool is not None]
    others = [(silhouette, rays, frame) for silhouette, rays, frame, tool in shapes if tool is None]
    # One tube, zone and cube in the scene: the likeliest of each. The cube is any region of the image that is its
    # top face: in the tube's silhouette, on the table alone, against the wall, or in a silhouette joined to the arm
    # that pulled it.
    tube = max(tubes, key=lambda t: t[1].features.area, default=None)
    zone = min(zones, key=lambda z: _misfit(z, knowledge.zone_size), default=None)
    in_tube = set(tube[0].contours.descendants(tube[0].index)) if tube and tube[0].contours is contours else set()
    cubes = []
    for face in faces:
        if wall is None or face != wall[0]:
            # A face of the wall's silhouette (a child of the same edges) is the cube against the wall.
            against = wall[1] if wall is not None and contours.parent[face] == contours.parent[wall[0]] else None
            if (cube := _cube_of(contours, face, tube[1] if face in in_tube else None, look, against)) is not None:
                cubes.append((face, cube))
    size = knowledge.cube_size
    cube = min(cubes, key=lambda c: abs(c[1].extent.width_x - size) + abs(c[1].extent.width_y - size), default=None)
    detections = tools + ([cube[1]] if cube else []) + ([tube[1]] if tube else [])
    detections += ([wall[1]] if wall else []) + ([zone] if zone else [])
    if with_unknown:
        for silhouette, rays, frame in others:
            if cube is None or not _holds(silhouette, contours, cube[0]):
                unknown = _unknown_of(rays, frame, look)
                if unknown is not None:
                    detections.append(unknown)
    return View(tuple(detections), brightness(grey))


def brightness(grey: np.ndarray) -> float:
    """The median grey level of an image (of every fourth pixel each way: as good, and cheaper)."""
    return float(np.median(grey[::4, ::4]))


def _tube_of(silhouette: Silhouette, rays: Rays, frame: Pose2, length: float, width: float,
             look: Look) -> Detection | None:
    """The tube, if the silhouette is its; its free space is the floor seen between its walls."""
    contours, knowledge = silhouette.contours, look.knowledge
    holes = contours.children(silhouette.index)
    floor = max(holes, key=contours.area, default=None)
    if floor is None or contours.area(floor) < 0.3 * contours.area(silhouette.index):
        return None
    if knowledge.tube_size is not None:
        # On the table's plane the silhouette is larger than the tube by the walls' lean, a few centimetres.
        tube_length, tube_width = knowledge.tube_size
        if not (tube_length - 0.03 <= length <= tube_length + 0.08 and tube_width - 0.03 <= width <= tube_width + 0.08):
            return None
    footprint = footprint_of(rays, knowledge.table_z, knowledge.tube_top_z, frame)
    features = classify_tube(footprint, knowledge) if footprint is not None else None
    if features is None:
        return None
    inner = footprint_of(look.rays(contours.boundary(floor)), knowledge.tube_floor_z, knowledge.tube_top_z, frame,
                         combine="outer")
    if inner is None or inner.box() is None:
        return None
    free = floor_box(inner)
    return tube_detection(tube_box(footprint), free, frame, features)


def _holds(silhouette: Silhouette, contours: Contours, face: int) -> bool:
    """Whether a silhouette (of the image's contours) holds the region `face` of the contours."""
    return silhouette.contours is contours and face in contours.descendants(silhouette.index)


def _misfit(detection: Detection, size) -> float:
    """How far a rectangle's sides are from those of the known size (its length and width, the longer first)."""
    long_side, short_side = max(size[0], size[1]), min(size[0], size[1])
    sides = sorted((detection.extent.width_x, detection.extent.width_y), reverse=True)
    return abs(sides[0] - long_side) + abs(sides[1] - short_side)


def _zone_of(rays: Rays, frame: Pose2, length: float, width: float, look: Look) -> Detection | None:
    """The zone, if a silhouette this long and wide on the table (its frame `frame`) is its: a flat rectangle of its
    size, drawn on the table."""
    zone_length, zone_width, raise_z = look.knowledge.zone_size
    long_side, short_side = max(zone_length, zone_width), min(zone_length, zone_width)
    if not (abs(length - long_side) <= 2 * ZONE_SIZE_TOLERANCE and abs(width - short_side) <= 2 * ZONE_SIZE_TOLERANCE):
        return None
    return _rectangle_of("zone", rays, look.knowledge.table_z + raise_z, frame, look.knowledge.zone_size,
                         ZONE_SIZE_TOLERANCE, ZONE_SIZE_TOLERANCE, lambda box: box)


def _rectangle_of(kind: str, rays: Rays, z: float, frame: Pose2, size, low: float, high: float,
                  seen_box) -> Detection | None:
    """The zone or the wall (`kind`, of known `size`: its length and width first) whose flat face on the plane at
    height z the rays go through, in the frame `frame`: a rectangle of that size, within `low` below and `high`
    above it (shapes.classify_rectangle); its box is `seen_box` of the face's (the wall's puts back what the cube
    hides)."""
    footprint = footprint_of(rays, z, z, frame)
    features = None if footprint is None else classify_rectangle(footprint, size[0], size[1], low, high)
    if features is None:
        return None
    return rectangle_detection(kind, seen_box(face_box(footprint)), frame, size[0], size[1], features)


def _wall_of(contours: Contours, face: int, look: Look, direction: float | None) -> Detection | None:
    """The wall, if region `face` of the contours is its top face (or the part of it a taller neighbour leaves in
    view: shapes.wall_box); its sides along `direction` (modulo a quarter turn; None: the face's own)."""
    knowledge = look.knowledge
    wall_length, wall_width, wall_height = knowledge.wall_size
    top = knowledge.table_z + wall_height
    low, high = min(wall_length, wall_width) - WALL_HIDDEN, max(wall_length, wall_width) + WALL_SIZE_TOLERANCE
    area = look.plane_area(contours.area(face), top)
    if not (0.5 * wall_length * wall_width <= area <= high ** 2 and look.plane_sides_within(contours.points[face], top,
                                                                                             0.8 * low, 1.1 * high)):
        return None
    rays = look.rays(contours.boundary(face))
    if rays.misses(top):
        return None
    if direction is None:
        (found,) = look.frames([contours.points[face]], [rays], top)
        if found is None:
            return None
        direction = found[0].yaw
    frame, length, width = object_frame(direction, rays.at(top))
    if not wall_sized(length, width, knowledge):
        return None
    camera = look.projector.X_WC.translation()
    return _rectangle_of("wall", rays, top, frame, knowledge.wall_size, WALL_HIDDEN, WALL_SIZE_TOLERANCE,
                         lambda box: wall_box(box, frame, camera, knowledge))


def _tool_sized(length: float, width: float) -> bool:
    """Whether a silhouette this long and wide (m, on the table) may be a tool's."""
    return 0.5 * TOOL_LENGTH[0] <= length <= 1.2 * TOOL_LENGTH[1] and width <= TOOL_LENGTH[1]


def _tools_of(rays: list[Rays], frames: list[Pose2], look: Look) -> list[Detection | None]:
    """The tools whose silhouettes the rays go through, seen in their frames (None for what is no tool)."""
    knowledge = look.knowledge
    footprints = footprints_of(rays, knowledge.table_z, knowledge.table_z + knowledge.tool_thickness, frames)
    seen = [k for k, footprint in enumerate(footprints) if footprint is not None]
    tools = [None] * len(footprints)
    for k, tool in zip(seen, classify_tools([footprints[k] for k in seen]), strict=True):
        if tool is not None:
            parts, features = tool
            tools[k] = tool_detection(parts, footprints[k].frame, features)
    return tools


def _cube_of(contours: Contours, face: int, tube: Detection | None, look: Look,
             wall: Detection | None = None) -> Detection | None:
    """The cube, if region `face` of the contours is its top face; in the tube (`tube`, whose silhouette holds
    the face) it stands on the tube's floor and the walls may hide a strip of it. There, seen square to the tube
    (within SQUARE_TO_TUBE), it is square to the tube: it lies on the tube's flat floor against a wall, and the
    tube's long walls give its direction far better than the cube's small top face, whose sides run into the
    walls' dark faces and shaded sides. So it is, on the table, to the reach task's `wall` it stands against (whose
    silhouette holds the face)."""
    knowledge = look.knowledge
    top = (knowledge.tube_floor_z if tube is not None else knowledge.table_z) + knowledge.cube_size
    low, high = 0.8 * CUBE_SIZE_RATIO[0] * knowledge.cube_size, 1.2 * CUBE_SIZE_RATIO[1] * knowledge.cube_size
    if not (low ** 2 <= look.plane_area(contours.area(face), top) <= high ** 2
            and look.plane_sides_within(contours.points[face], top, low, high)):
        return None
    rays = look.rays(contours.boundary(face))
    if rays.misses(top):
        return None
    frame, length, width = rectangle_frame(rays.at(top))  # a small square: its rectangle is its frame
    if not (low <= width and length <= high):
        return None
    if (against := tube or wall) is not None:
        # The cube's axes named as the tube's (or the wall's): x along the tube's axis.
        turns = round(wrap_angle(against.pose.yaw - frame.yaw) / (math.pi / 2))
        yaw = wrap_angle(frame.yaw + turns * math.pi / 2)
        if abs(wrap_angle(yaw - against.pose.yaw)) < SQUARE_TO_TUBE:
            yaw = against.pose.yaw
        frame = Pose2(frame.x, frame.y, yaw)
    footprint = footprint_of(rays, top, top, frame, cleaning=CUBE_CLEANING * knowledge.cube_size)
    features = classify_cube(footprint, knowledge) if footprint is not None else None
    if features is None:
        return None
    box = face_box(footprint)
    if tube is not None:
        box = cube_behind_walls(box, frame, tube, look.projector.X_WC.translation(), knowledge)
    elif wall is not None and frame.yaw == wall.pose.yaw:
        box = cube_against_wall(box, frame, wall, knowledge)
    return cube_detection(box, frame, features)


def _unknown_of(rays: Rays, frame: Pose2, look: Look) -> Detection | None:
    """An unknown shape, taken to be as flat as the tools (its height is not known)."""
    knowledge = look.knowledge
    footprint = footprint_of(rays, knowledge.table_z, knowledge.table_z + knowledge.tool_thickness, frame)
    return unknown_detection(footprint, knowledge) if footprint is not None else None
