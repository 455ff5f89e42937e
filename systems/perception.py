"""Object detection (section 4.2 and Algorithm 1 of the paper): the ObjectDetector system and its algorithm.

Algorithm 1, per image: Gaussian smoothing, Canny edges on the grey image, contours of the edge map, and each
contour classified by the shape of its polygon (approxPolyDP): number of edges, area, angles between adjacent
sides, convexity and perimeter. Shape decides the class, never colour: a tube is a rectangle of the tube's size
with its floor as a hole, a tool a long rectilinear shape (a stick a thin convex rectangle, an L or a T the
non-convex ones, split into the handle and its hooks), the cube a square face of about the cube's size. Every
object is an axis-aligned prism, reported as its min/max corner points in the table plane of W.

Pixels reach the table plane through the camera model. A prism seen from above shows its top face and the side
faces that look towards the camera, so its silhouette is larger than its footprint. Projecting the silhouette
onto the plane of the object's base and onto the plane of its top face gives, on every side, one exact bound
and one too large, so the footprint is the intersection of the two projections: each bound is the inner one.
A hole seen through an opening (the tube's floor between its walls) is the other way round: the union. The
cube's side faces run into the dark faces of the tube's walls, so the cube is found by its top face alone,
projected onto its own plane; where a wall higher than the cube hides a strip of it, the cube is against that
wall. The heights (table, the tube's floor and walls, the cube, the tools) are background knowledge from the
scenario, as are the cameras' intrinsics and the global camera's pose; the wrist camera's pose comes from the
forward kinematics of Baxter's joint state.

The record (PrimitiveStates): the cube `cube`, the tube `tube` (its free space: the inner floor between its
walls, docs/conventions.md) and the tools `tool_1`, `tool_2`, ... numbered when first seen, from the robot's
left to its right, and matched by place from one look to the next. The global camera gives the world; the
wrist camera refines what it sees whole and follows the tool in the gripper (`held_tool`). An object the
cameras do not see keeps its last place. A dark image, or a first look without the cube and the tube, gives
an empty record flagged invalid with the reason.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import cv2
import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import EventStatus, LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from systems.baxter_names import FINGER_JOINTS, FINGERTIP_OVERLAP, GRIPPER_FRAME, WRIST_CAMERA_FRAME
from systems.messages import Box2, DetectedObject, Hook, Pose2, PrimitiveStates
from systems.tool_geometry import grasp_height

# Algorithm 1, steps 2 to 4. The Canny thresholds are grey levels of the smoothed image (L1 Sobel gradient);
# they are what makes the detector fail in low light, as the paper's does.
GAUSSIAN_KERNEL = (5, 5)
CANNY_LOW, CANNY_HIGH = 12, 36
# Polygon approximation tolerance in the table plane, and the cell size of footprint rasters.
POLYGON_TOLERANCE = 0.002
FOOTPRINT_CELL = 0.0005
CLEANING = 0.005  # footprints are cleaned of details narrower than this (a cube's: CUBE_CLEANING of its size)
CUBE_CLEANING = 0.3
# A right angle within this tolerance (degrees) counts as one: everything is axis aligned.
ANGLE_TOLERANCE = 20.0
# A side of a polygon within this angle (degrees) of x or y runs along it; a short one further off is a corner
# cut off by smoothing.
SIDE_TOLERANCE = 12.0
# The longest such cut: smoothing cuts a pixel or two, and at an inner corner of a footprint the two projections
# of the silhouette overlap in a sliver (about the tool's thickness times its distance from the camera's axis
# over the camera's height).
CUT_CORNER = 0.015


@dataclass(frozen=True)
class CameraModel:
    """A pinhole camera as Drake's RgbdSensor renders it: pixel (col, row) is sampled at (col + 0.5, row + 0.5)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float


def pixels_to_plane(pixels: np.ndarray, camera: CameraModel, X_WC: RigidTransform, z: float) -> np.ndarray:
    """Where the rays through pixel indices (N x 2, col and row) meet the horizontal plane at height z: (N x 2)
    x and y in W. Rays that do not go down to the plane give NaN."""
    pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
    d_C = np.stack([(pixels[:, 0] + 0.5 - camera.cx) / camera.fx,
                    (pixels[:, 1] + 0.5 - camera.cy) / camera.fy, np.ones(len(pixels))])
    d_W = X_WC.rotation().matrix() @ d_C
    p_WC = X_WC.translation()
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (z - p_WC[2]) / d_W[2]
    s = np.where(s > 0, s, np.nan)
    return (p_WC[:2, None] + s * d_W[:2]).T


def plane_to_pixels(xy: np.ndarray, z: float, camera: CameraModel, X_WC: RigidTransform) -> np.ndarray:
    """The image coordinates (N x 2, col and row, continuous: pixel (c, r) covers [c, c + 1)) of points of the
    plane at height z."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    p_W = np.column_stack([xy, np.full(len(xy), z)])
    p_C = X_WC.inverse().multiply(p_W.T)
    return np.column_stack([camera.fx * p_C[0] / p_C[2] + camera.cx, camera.fy * p_C[1] / p_C[2] + camera.cy])


@dataclass(frozen=True)
class Knowledge:
    """Background knowledge about the objects: the heights of the planes they are bounded by, and their sizes
    as far as classification needs them."""

    table_z: float
    tube_floor_z: float  # top of the tube's floor plate: the free space, and the cube's base inside the tube
    tube_top_z: float  # top of the tube's walls
    cube_size: float
    tool_thickness: float
    tube_size: tuple[float, float] | None = None  # the tube's outer length (x) and width (y); None: any


# ----------------------------------------------------------------------------------------------------------------
# Algorithm 1, steps 1 to 4: smoothing, edges, contours.

@dataclass(frozen=True)
class Contours:
    """The contours of the edge map, with their hierarchy: `parent[i]` is the index of the contour that encloses
    contour i (-1 for none). A contour at even depth is the outline of a connected set of edges (an object's
    silhouette); at odd depth it bounds a region between edges (a face, or the floor seen through the tube)."""

    points: tuple[np.ndarray, ...]
    parent: np.ndarray
    depth: np.ndarray

    def is_hole(self, i: int) -> bool:
        return bool(self.depth[i] % 2)

    def children(self, i: int) -> list[int]:
        return [int(k) for k in np.flatnonzero(self.parent == i)]

    def ancestors(self, i: int) -> list[int]:
        found = []
        k = int(self.parent[i])
        while k >= 0:
            found.append(k)
            k = int(self.parent[k])
        return found

    def boundary(self, i: int) -> np.ndarray:
        """The boundary of what contour i encloses, through the middle of the three-pixel edges, where Canny put
        them: a silhouette's outline is one pixel outside that, a region's one pixel inside."""
        points = self.points[i]
        x, y, w, h = cv2.boundingRect(points)
        corner = np.array([x - 2, y - 2])
        mask = np.zeros((h + 4, w + 4), np.uint8)
        cv2.drawContours(mask, [points - corner], -1, 1, thickness=cv2.FILLED)
        mask = (cv2.dilate if self.is_hole(i) else cv2.erode)(mask, np.ones((3, 3), np.uint8))
        outlines, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        if not outlines:
            return points
        return max(outlines, key=cv2.contourArea).reshape(-1, 2) + corner


def grey_of(rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(np.ascontiguousarray(rgb[:, :, :3]), cv2.COLOR_RGB2GRAY)


def edge_map(grey: np.ndarray) -> np.ndarray:
    """Gaussian smoothing and Canny edges, thickened to three pixels: a closing bridges short gaps along an edge
    and the dilation those where edges meet at a corner, so that every face is a region of its own."""
    edges = cv2.Canny(cv2.GaussianBlur(grey, GAUSSIAN_KERNEL, 0), CANNY_LOW, CANNY_HIGH)
    edges = cv2.morphologyEx(edges, cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8))
    return cv2.dilate(edges, np.ones((3, 3), np.uint8))


def find_contours(edges: np.ndarray) -> Contours:
    points, hierarchy = cv2.findContours(edges, cv2.RETR_TREE, cv2.CHAIN_APPROX_NONE)
    if hierarchy is None:
        return Contours((), np.zeros(0, int), np.zeros(0, int))
    parent = hierarchy[0][:, 3].astype(int)
    depth = np.zeros(len(points), int)
    for i in range(len(points)):
        k = parent[i]
        while k >= 0:
            depth[i] += 1
            k = parent[k]
    return Contours(tuple(p.reshape(-1, 2) for p in points), parent, depth)


def touches_border(points: np.ndarray, camera: CameraModel) -> bool:
    """A contour on the image border belongs to something only partly in view."""
    return bool(points[:, 0].min() <= 0 or points[:, 1].min() <= 0 or points[:, 0].max() >= camera.width - 1
                or points[:, 1].max() >= camera.height - 1)


# ----------------------------------------------------------------------------------------------------------------
# Algorithm 1, step 6: the shape of a contour in the table plane.

@dataclass(frozen=True)
class ShapeFeatures:
    """The paper's contour properties, in the table plane: the polygon's vertices, the area (m^2), the
    perimeter (m), the interior angles (degrees), convexity, and the extents along x and y (m)."""

    vertices: int
    area: float
    perimeter: float
    angles: tuple[float, ...]
    convex: bool
    width_x: float
    width_y: float

    @property
    def rectilinear(self) -> bool:
        """Every corner is a right angle, inwards (90) or outwards (270)."""
        return all(min(abs(a - 90.0), abs(a - 270.0)) <= ANGLE_TOLERANCE for a in self.angles)

    @property
    def aspect(self) -> float:
        return max(self.width_x, self.width_y) / max(min(self.width_x, self.width_y), 1e-9)


def polygon_features(polygon: np.ndarray) -> ShapeFeatures:
    """Features of a simple polygon given by its vertices (N x 2, metres), counter-clockwise or clockwise."""
    p = np.asarray(polygon, dtype=float).reshape(-1, 2)
    after = np.roll(p, -1, axis=0)
    area = abs(float(np.sum(p[:, 0] * after[:, 1] - after[:, 0] * p[:, 1]))) / 2
    perimeter = float(np.sum(np.linalg.norm(after - p, axis=1)))
    angles = tuple(float(a) for a in interior_angles(p))
    convex = len(p) >= 3 and all(a <= 180.0 + 1e-6 for a in angles)
    return ShapeFeatures(len(p), area, perimeter, angles, convex, float(np.ptp(p[:, 0])), float(np.ptp(p[:, 1])))


def interior_angles(p: np.ndarray) -> np.ndarray:
    """Interior angle at each vertex of a simple polygon (degrees; above 180 at reflex vertices, which turn
    against the polygon's orientation)."""
    before, after = np.roll(p, 1, axis=0), np.roll(p, -1, axis=0)
    u, v = before - p, after - p
    inner = np.degrees(np.arctan2(np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]), np.sum(u * v, axis=1)))
    turn = (p - before)[:, 0] * (after - p)[:, 1] - (p - before)[:, 1] * (after - p)[:, 0]
    orientation = np.sign(np.sum(p[:, 0] * after[:, 1] - after[:, 0] * p[:, 1])) or 1.0
    return np.where(turn * orientation < 0, 360.0 - inner, inner)


def square_corners(polygon: np.ndarray, short: float) -> np.ndarray:
    """Undoes what smoothing does to a polygon's corners: drops vertices on a straight line (the approximation
    keeps its starting point) and replaces a corner cut off by a short diagonal edge (every true side runs
    along x or y) with the corner itself."""
    p = np.asarray(polygon, float)
    changed = True
    while changed and len(p) > 3:
        changed = False
        angles = interior_angles(p)
        straight = np.abs(angles - 180.0) < ANGLE_TOLERANCE
        if straight.any():
            p = p[~straight]
            changed = True
            continue
        n = len(p)
        lengths = np.linalg.norm(np.roll(p, -1, axis=0) - p, axis=1)
        for i in np.argsort(lengths):
            j = (i + 1) % n
            if lengths[i] >= short or n <= 4:
                break
            dx, dy = np.abs(p[j] - p[i])
            if math.degrees(math.atan2(min(dx, dy), max(dx, dy))) < SIDE_TOLERANCE:
                continue  # along x or y: a true side, however short
            corner = _line_intersection(p[i - 1], p[i], p[j], p[(j + 1) % n])
            if corner is None or max(np.linalg.norm(corner - p[i]), np.linalg.norm(corner - p[j])) > short:
                continue  # a step between parallel sides, not a cut corner
            p = np.delete(p, j, axis=0)
            p[i if j > i else i - 1] = corner
            changed = True
            break
    return p


def _line_intersection(a0, a1, b0, b1) -> np.ndarray | None:
    """Where the line through a0, a1 meets the line through b0, b1 (None if they are parallel)."""
    da, db = a1 - a0, b1 - b0
    denominator = da[0] * db[1] - da[1] * db[0]
    if abs(denominator) < 1e-12 * (np.linalg.norm(da) * np.linalg.norm(db) + 1e-30):
        return None
    t = ((b0 - a0)[0] * db[1] - (b0 - a0)[1] * db[0]) / denominator
    return a0 + t * da


# ----------------------------------------------------------------------------------------------------------------
# Footprints: the exact box trick, on a raster of the table plane.

@dataclass(frozen=True)
class Footprint:
    """A region of the table plane as a raster: cell (row, col) is the square at
    (x0 + col * cell, y0 + row * cell), of side `cell`."""

    mask: np.ndarray
    x0: float
    y0: float
    cell: float = FOOTPRINT_CELL

    def columns_x(self, cols) -> np.ndarray:
        return self.x0 + np.asarray(cols, float) * self.cell

    def rows_y(self, rows) -> np.ndarray:
        return self.y0 + np.asarray(rows, float) * self.cell

    def box(self) -> Box2 | None:
        rows, cols = np.nonzero(self.mask)
        if len(rows) == 0:
            return None
        return Box2(float(self.columns_x(cols.min())), float(self.rows_y(rows.min())),
                    float(self.columns_x(cols.max() + 1)), float(self.rows_y(rows.max() + 1)))

    def cleaned(self, size: float) -> Footprint:
        """The footprint closed, then opened, by a square of side `size`: notches and spikes narrower than that
        (the edge's place wavers by a pixel or two along a boundary, more where thin faces meet) go, while
        axis-aligned rectangles and their unions, outer and inner corners alike, stay exactly as they are."""
        cells = 2 * int(round(size / self.cell / 2)) + 1  # odd, so that the square is centred
        kernel = np.ones((cells, cells), np.uint8)
        mask = cv2.copyMakeBorder(self.mask.astype(np.uint8), cells, cells, cells, cells, cv2.BORDER_CONSTANT,
                                  value=0)
        mask = cv2.morphologyEx(cv2.morphologyEx(mask, cv2.MORPH_CLOSE, kernel), cv2.MORPH_OPEN, kernel)
        return Footprint(mask[cells:-cells, cells:-cells].astype(bool), self.x0, self.y0, self.cell)

    def outline(self, tolerance: float = POLYGON_TOLERANCE, hull: bool = False) -> np.ndarray:
        """The polygon of the largest region (or its convex hull), simplified to `tolerance`, in metres."""
        contours, _ = cv2.findContours(self.mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        if not contours:
            return np.zeros((0, 2))
        largest = max(contours, key=cv2.contourArea)
        if hull:
            largest = cv2.convexHull(largest)
        polygon = cv2.approxPolyDP(largest, tolerance / self.cell, True).reshape(-1, 2).astype(float)
        polygon = np.column_stack([self.columns_x(polygon[:, 0] + 0.5), self.rows_y(polygon[:, 1] + 0.5)])
        return square_corners(polygon, CUT_CORNER)

    @property
    def area(self) -> float:
        return float(np.count_nonzero(self.mask)) * self.cell ** 2

    def solidity(self) -> float:
        """The area over the area of the convex hull: 1 for a convex region."""
        contours, _ = cv2.findContours(self.mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        if not contours:
            return 0.0
        largest = max(contours, key=cv2.contourArea)
        return float(cv2.contourArea(largest) / max(cv2.contourArea(cv2.convexHull(largest)), 1e-9))


def rasterize(polygons: list[np.ndarray], combine: str, cell: float = FOOTPRINT_CELL) -> Footprint:
    """The intersection (`combine="inner"`, a solid's footprint) or the union (`"outer"`, a hole's) of polygons
    in the table plane."""
    everything = np.concatenate(polygons)
    x0, y0 = everything.min(axis=0) - 2 * cell
    x1, y1 = everything.max(axis=0) + 2 * cell
    shape = (int(math.ceil((y1 - y0) / cell)) + 1, int(math.ceil((x1 - x0) / cell)) + 1)
    mask = None
    shift = 4  # fillPoly's fixed point bits: sub-cell vertices
    for polygon in polygons:
        layer = np.zeros(shape, np.uint8)
        vertices = np.round((polygon - [x0, y0]) / cell * (1 << shift) - 0.5 * (1 << shift)).astype(np.int32)
        cv2.fillPoly(layer, [vertices], 1, lineType=cv2.LINE_8, shift=shift)
        mask = layer if mask is None else (mask & layer if combine == "inner" else mask | layer)
    return Footprint(mask.astype(bool), float(x0), float(y0), cell)


def footprint_of(points: np.ndarray, camera: CameraModel, X_WC: RigidTransform, z_low: float, z_high: float,
                 combine: str = "inner", cleaning: float = CLEANING) -> Footprint | None:
    """The footprint of a prism between heights z_low and z_high whose silhouette (or, for a hole, whose
    visible floor) is the contour `points` (pixel indices), cleaned of details narrower than `cleaning`."""
    polygons = [pixels_to_plane(points, camera, X_WC, z) for z in (z_low, z_high)]
    if any(np.isnan(p).any() for p in polygons):
        return None
    return rasterize(polygons, combine).cleaned(cleaning)


# ----------------------------------------------------------------------------------------------------------------
# Tools: handle and hooks.

@dataclass(frozen=True)
class ToolParts:
    handle: Box2
    hooks: tuple[Hook, ...]


def split_tool(footprint: Footprint, min_hook_length: float = 0.008) -> ToolParts | None:
    """A tool's footprint, split into the handle along x and the hooks sticking out of it sideways.

    The handle spans the tool's whole length; in most columns the footprint is just the handle, so the handle's
    sides are the median of the columns' lowest and highest cells. A hook is a run of columns reaching at least
    `min_hook_length` beyond a side; its extent along x is measured halfway out, clear of the corner where it
    meets the handle."""
    mask = footprint.mask
    columns = np.flatnonzero(mask.any(axis=0))
    if len(columns) < 2:
        return None
    occupied = mask[:, columns]
    low = np.argmax(occupied, axis=0)
    high = mask.shape[0] - 1 - np.argmax(occupied[::-1], axis=0)
    handle_low, handle_high = int(np.median(low)), int(np.median(high))
    if handle_high <= handle_low:
        return None
    cell = footprint.cell
    reach = int(round(min_hook_length / cell))
    handle = Box2(float(footprint.columns_x(columns[0])), float(footprint.rows_y(handle_low)),
                  float(footprint.columns_x(columns[-1] + 1)), float(footprint.rows_y(handle_high + 1)))
    hooks = []
    for side, beyond in (("left", high > handle_high + reach), ("right", low < handle_low - reach)):
        for start, stop in _runs(beyond):
            run = columns[start:stop]
            if side == "left":
                tip = int(high[start:stop].max())
                middle_row = (handle_high + tip) // 2
                y_min, y_max = handle.y_max, float(footprint.rows_y(tip + 1))
            else:
                tip = int(low[start:stop].min())
                middle_row = (handle_low + tip) // 2
                y_min, y_max = float(footprint.rows_y(tip)), handle.y_min
            # The hook's columns halfway out, within its run widened by the handle's corner allowance.
            window = slice(max(run[0] - reach, 0), min(run[-1] + reach + 1, mask.shape[1]))
            across = np.flatnonzero(mask[middle_row, window]) + window.start
            if len(across) == 0:
                continue
            x_min, x_max = float(footprint.columns_x(across.min())), float(footprint.columns_x(across.max() + 1))
            if x_max - x_min < 2 * cell or y_max - y_min < 2 * cell:
                continue
            hooks.append(Hook(Box2(x_min, y_min, x_max, y_max), hook_end(handle, 0.5 * (x_min + x_max)), side))
    return ToolParts(handle, tuple(sorted(hooks, key=lambda h: (h.box.x_min, h.side))))


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) of every run of True."""
    padded = np.concatenate([[False], flags, [False]]).astype(int)
    changes = np.flatnonzero(np.diff(padded))
    return list(zip(changes[::2], changes[1::2], strict=True))


def hook_end(handle: Box2, x: float) -> str:
    """Which end of the handle a hook centred at x is at: the back (+x) third, the front third, or the middle."""
    u = (x - handle.x_min) / handle.width_x
    return "back" if u > 2 / 3 else "front" if u < 1 / 3 else "middle"


def expected_vertices(parts: ToolParts) -> int:
    """The corners of a handle with these hooks: four, and per hook two where it is flush with an end of the
    handle (the hook's outer side continues the handle's end), else four."""
    corners = 4
    tolerance = 2 * POLYGON_TOLERANCE
    for hook in parts.hooks:
        flush = (abs(hook.box.x_max - parts.handle.x_max) < tolerance
                 or abs(hook.box.x_min - parts.handle.x_min) < tolerance)
        corners += 2 if flush else 4
    return corners


@dataclass(frozen=True)
class Detection:
    """One object found in one image, before it has an id."""

    kind: str
    box: Box2
    parts: ToolParts | None = None
    free_space: Box2 | None = None  # a tube's: its inner floor, the free space between its walls
    features: ShapeFeatures | None = None


# ----------------------------------------------------------------------------------------------------------------
# Algorithm 1, steps 5 to 8: classify each contour; the min/max corner points of cubes, tubes and tools.

# What a tool, a tube and a cube can look like, in metres (background knowledge, loose on purpose).
TOOL_HANDLE_WIDTH = (0.005, 0.045)
TOOL_LENGTH = (0.10, 0.60)
TOOL_MAX_HOOK_LENGTH = 0.15
TUBE_MIN_AREA = 0.01
TUBE_SIZE_TOLERANCE = 0.01
CUBE_SIZE_RATIO = (0.6, 1.4)
MIN_CONTOUR_PIXELS = 40.0
WALL_CONTACT = 0.002  # a cube's side this close to where a wall hides the cube is against that wall


def classify_tool(footprint: Footprint) -> tuple[ToolParts, ShapeFeatures] | None:
    """A tool is rectilinear and long: a stick is a convex thin rectangle, a tool with hooks a non-convex
    polygon whose corners are those of its handle and hooks (L: one hook, T: two hooks or one in the middle)."""
    outline = footprint.outline()
    if len(outline) < 4:
        return None
    features = polygon_features(outline)
    if not features.rectilinear:
        return None
    parts = split_tool(footprint)
    if parts is None:
        return None
    handle = parts.handle
    if not (TOOL_HANDLE_WIDTH[0] <= handle.width_y <= TOOL_HANDLE_WIDTH[1]
            and TOOL_LENGTH[0] <= handle.width_x <= TOOL_LENGTH[1] and handle.width_x >= 5 * handle.width_y):
        return None
    if any(h.box.width_y > TOOL_MAX_HOOK_LENGTH for h in parts.hooks):
        return None
    if features.convex != (not parts.hooks) or features.vertices != expected_vertices(parts):
        return None
    # The handle and the hooks make up the shape: its area (of the region: a thin shape's polygon is too
    # coarse for it) and its perimeter are theirs.
    area = handle.width_x * handle.width_y + sum(h.box.width_x * h.box.width_y for h in parts.hooks)
    perimeter = 2 * (handle.width_x + handle.width_y) + sum(2 * h.box.width_y for h in parts.hooks)
    if abs(footprint.area - area) > 0.1 * area or abs(features.perimeter - perimeter) > 0.1 * perimeter:
        return None
    return parts, features


def classify_cube(footprint: Footprint, knowledge: Knowledge) -> ShapeFeatures | None:
    """A cube's top face: a convex square of about the cube's size. The top face of a small cube is a few dozen
    pixels across, so a pixel's step along a side (where a sliver of a side face shows) is a large part of it:
    convexity is measured as solidity, and the corners are those of the hull simplified to a tenth of a side."""
    outline = footprint.outline(tolerance=0.1 * knowledge.cube_size, hull=True)
    if len(outline) < 4:
        return None
    features = polygon_features(outline)
    low, high = (r * knowledge.cube_size for r in CUBE_SIZE_RATIO)
    if (features.vertices == 4 and features.rectilinear and footprint.solidity() > 0.9 and features.aspect < 1.3
            and low <= features.width_x <= high and low <= features.width_y <= high
            and low ** 2 <= features.area <= high ** 2 and 4 * low <= features.perimeter <= 4 * high):
        return features
    return None


def classify_tube(footprint: Footprint, knowledge: Knowledge) -> ShapeFeatures | None:
    """A tube's silhouette: a region that nearly fills its bounding box (its mouth is lower than its walls, so
    the footprint has a shallow notch there) and is the tube's size, with the floor as a hole (checked by the
    caller). A tool in the tube, or the arm above it, joins its silhouette: then it is no tube."""
    outline = footprint.outline()
    if len(outline) < 4:
        return None
    features = polygon_features(outline)
    if features.area < TUBE_MIN_AREA or features.area < 0.9 * features.width_x * features.width_y:
        return None
    if knowledge.tube_size is not None and max(abs(features.width_x - knowledge.tube_size[0]),
                                               abs(features.width_y - knowledge.tube_size[1])) > TUBE_SIZE_TOLERANCE:
        return None
    return features


def cube_behind_walls(cube: Box2, inner: Box2, camera_position: np.ndarray, knowledge: Knowledge) -> Box2:
    """The cube's box with each side the tube's walls hide from the camera moved out to the wall.

    A wall higher than the cube hides a strip of the cube's top next to it when the camera looks over that wall:
    the strip between the wall and where the line of sight over the wall's inner top edge meets the plane of the
    cube's top. A side of the cube that ends at that line (within a pixel or two) is against the wall."""
    top = knowledge.tube_floor_z + knowledge.cube_size
    if top >= knowledge.tube_top_z:
        return cube
    c = np.asarray(camera_position, float)
    scale = (top - c[2]) / (knowledge.tube_top_z - c[2])

    def sight(x: float, y: float) -> np.ndarray:
        """Where the line of sight over the wall's edge at (x, y) meets the plane of the cube's top."""
        return c[:2] + (np.array([x, y]) - c[:2]) * scale

    x_mid, y_mid = cube.center
    x_min, y_min, x_max, y_max = cube.corners()
    tolerance = WALL_CONTACT
    line = sight(x_mid, inner.y_min)[1]
    if line > inner.y_min and y_min < line + tolerance:
        y_min = inner.y_min
    line = sight(x_mid, inner.y_max)[1]
    if line < inner.y_max and y_max > line - tolerance:
        y_max = inner.y_max
    line = sight(inner.x_max, y_mid)[0]
    if line < inner.x_max and x_max > line - tolerance:
        x_max = inner.x_max
    return Box2(x_min, y_min, x_max, y_max)


@dataclass(frozen=True)
class View:
    """What one image shows: its detections and its median grey level (0..255)."""

    detections: tuple[Detection, ...]
    brightness: float

    def of_kind(self, kind: str) -> tuple[Detection, ...]:
        return tuple(d for d in self.detections if d.kind == kind)


def detect_objects(rgb: np.ndarray, camera: CameraModel, X_WC: RigidTransform, knowledge: Knowledge) -> View:
    """Algorithm 1 on one image: every cube, tube and tool it shows wholly, in the table plane of W.

    A contour that outlines a set of edges is a silhouette: a tube (with its floor as the largest hole in it) or
    a tool. A contour around a region between edges is a face: the cube is its top face, as its side faces run
    into the dark faces of the tube's walls. Objects cut by the image's border are left out."""
    grey = grey_of(rgb)
    contours = find_contours(edge_map(grey))
    candidates = {i for i, p in enumerate(contours.points)
                  if cv2.contourArea(p) >= MIN_CONTOUR_PIXELS and not touches_border(p, camera)}
    silhouettes = sorted(i for i in candidates if not contours.is_hole(i))
    tubes = {i: tube for i in silhouettes if (tube := _tube_of(contours, i, candidates, camera, X_WC, knowledge))}
    tools = [tool for i in silhouettes if i not in tubes
             and (tool := _tool_of(contours.boundary(i), camera, X_WC, knowledge))]
    cubes = []
    for i in sorted(candidates - set(silhouettes)):
        tube = next((tubes[k] for k in contours.ancestors(i) if k in tubes), None)
        cube = _cube_of(contours.boundary(i), tube, camera, X_WC, knowledge)
        if cube is not None:
            cubes.append(cube)
    # One cube and one tube in the scene: the likeliest of each.
    cube = min(cubes, key=lambda d: abs(d.box.width_x - knowledge.cube_size) + abs(d.box.width_y - knowledge.cube_size),
               default=None)
    detections = tools + ([cube] if cube is not None else [])
    if tubes:
        detections.append(max(tubes.values(), key=lambda d: d.features.area))
    return View(tuple(detections), float(np.median(grey)))


def _tube_of(contours: Contours, i: int, candidates, camera: CameraModel, X_WC: RigidTransform,
             knowledge: Knowledge) -> Detection | None:
    """The tube, if contour i is its silhouette; its free space is the floor seen between its walls."""
    holes = [k for k in contours.children(i) if k in candidates]
    floor = max(holes, key=lambda k: cv2.contourArea(contours.points[k]), default=None)
    if floor is None or cv2.contourArea(contours.points[floor]) < 0.3 * cv2.contourArea(contours.points[i]):
        return None
    silhouette = contours.boundary(i)
    if knowledge.tube_size is not None:
        length, width = knowledge.tube_size
        # On the table's plane the silhouette is larger than the tube by the walls' lean, a few centimetres.
        if not _extent_within(silhouette, camera, X_WC, knowledge.table_z, (length - 0.03, length + 0.08),
                              (width - 0.03, width + 0.08)):
            return None
    footprint = footprint_of(silhouette, camera, X_WC, knowledge.table_z, knowledge.tube_top_z)
    features = classify_tube(footprint, knowledge) if footprint is not None else None
    if features is None:
        return None
    inner = footprint_of(contours.boundary(floor), camera, X_WC, knowledge.tube_floor_z, knowledge.tube_top_z,
                         combine="outer")
    if inner is None:
        return None
    return Detection("tube", footprint.box(), free_space=inner.box(), features=features)


def _tool_of(silhouette: np.ndarray, camera: CameraModel, X_WC: RigidTransform, knowledge: Knowledge
             ) -> Detection | None:
    if not _extent_within(silhouette, camera, X_WC, knowledge.table_z, (0.5 * TOOL_LENGTH[0], 1.2 * TOOL_LENGTH[1]),
                          (0.0, TOOL_LENGTH[1])):
        return None
    footprint = footprint_of(silhouette, camera, X_WC, knowledge.table_z, knowledge.table_z + knowledge.tool_thickness)
    tool = classify_tool(footprint) if footprint is not None else None
    if tool is None:
        return None
    parts, features = tool
    return Detection("tool", footprint.box(), parts=parts, features=features)


def _cube_of(face: np.ndarray, tube: Detection | None, camera: CameraModel, X_WC: RigidTransform,
             knowledge: Knowledge) -> Detection | None:
    """The cube, if the region `face` is its top face; in the tube (`tube` encloses the face) it stands on the
    tube's floor, and the walls may hide a strip of it."""
    top = (knowledge.tube_floor_z if tube is not None else knowledge.table_z) + knowledge.cube_size
    sizes = (0.8 * CUBE_SIZE_RATIO[0] * knowledge.cube_size, 1.2 * CUBE_SIZE_RATIO[1] * knowledge.cube_size)
    if not _extent_within(face, camera, X_WC, top, sizes, sizes):
        return None
    footprint = footprint_of(face, camera, X_WC, top, top, cleaning=CUBE_CLEANING * knowledge.cube_size)
    features = classify_cube(footprint, knowledge) if footprint is not None else None
    if features is None:
        return None
    box = footprint.box()
    if tube is not None:
        box = cube_behind_walls(box, tube.free_space, X_WC.translation(), knowledge)
    return Detection("cube", box, features=features)


def _extent_within(points: np.ndarray, camera: CameraModel, X_WC: RigidTransform, z: float, x_range, y_range) -> bool:
    """Whether a contour, projected on the plane at height z, spans x and y within the ranges: a quick test
    before the footprint (the longer side either way for x_range, as a tool may be turned)."""
    xy = pixels_to_plane(points, camera, X_WC, z)
    if np.isnan(xy).any():
        return False
    spans = sorted(np.ptp(xy, axis=0), reverse=True)
    return bool(x_range[0] <= spans[0] <= x_range[1] and y_range[0] <= spans[1] <= y_range[1])


# ----------------------------------------------------------------------------------------------------------------
# A tool held in the gripper, seen by the wrist camera.

# Where a held tool is: the behaviours take a tool with the gripper frame at tool_geometry.grasp_height above
# the tool's base, and the fingers close on the handle, their joints' opening exceeding the gap between the
# fingertips by FINGERTIP_OVERLAP.
GRIP_TOLERANCE = 0.004  # the fingers hold a handle when their gap is its width within this


@dataclass(frozen=True)
class HandleView:
    """The part of a held tool's handle the wrist camera sees (a box in the plane of the handle's top face), and
    whether its end away from the gripper is the handle's end rather than the image's border."""

    box: Box2
    end_visible: bool


def held_handle(rgb: np.ndarray, camera: CameraModel, X_WC: RigidTransform, p_WG: np.ndarray,
                knowledge: Knowledge) -> HandleView | None:
    """The held tool's handle as the wrist camera sees it: the top face of a band along x, as wide as a handle
    and centred on the gripper, from the gripper's body (which hides the rest) to the handle's end (with a hook
    there, if the tool has one at that end) or to the image's border. None if the image shows no such band."""
    top = p_WG[2] - grasp_height(knowledge.tool_thickness) + knowledge.tool_thickness
    edges = edge_map(grey_of(rgb))
    # The image's border closes a band that runs out of view.
    edges[[0, -1], :] = 255
    edges[:, [0, -1]] = 255
    contours = find_contours(edges)
    best = None
    for i, points in enumerate(contours.points):
        if not contours.is_hole(i) or cv2.contourArea(points) < MIN_CONTOUR_PIXELS:
            continue
        boundary = contours.boundary(i)
        footprint = footprint_of(boundary, camera, X_WC, top, top)
        parts = split_tool(footprint) if footprint is not None else None
        if parts is None:
            continue
        band = parts.handle
        near_end = min(abs(band.x_min - p_WG[0]), abs(band.x_max - p_WG[0]))
        if (TOOL_HANDLE_WIDTH[0] <= band.width_y <= TOOL_HANDLE_WIDTH[1] and band.width_x > band.width_y
                and abs(band.center[1] - p_WG[1]) < band.width_y / 2 and near_end < HELD_REACH):
            if best is None or band.width_x > best.box.width_x:
                best = HandleView(band, not _reaches_border(boundary, camera))
    return best


def _reaches_border(points: np.ndarray, camera: CameraModel, margin: int = 3) -> bool:
    return bool(points[:, 0].min() <= margin or points[:, 1].min() <= margin
                or points[:, 0].max() >= camera.width - 1 - margin or points[:, 1].max() >= camera.height - 1 - margin)


HELD_REACH = 0.06  # the band of a held handle starts within this of the gripper, where the gripper's body ends


@dataclass(frozen=True)
class Grasp:
    """The tool in the gripper, and where its handle's centre is relative to the gripper frame (W's x and y)."""

    tool_id: str
    offset: tuple[float, float]


NO_GRASP = None


def moved_tool(tool: DetectedObject, handle_center: tuple[float, float]) -> DetectedObject:
    """The same tool, translated so that its handle is centred at `handle_center`."""
    return dataclasses.replace(tool, pose=Pose2(handle_center[0], handle_center[1], tool.pose.yaw))


def follow_grasp(record: PrimitiveStates, grasp: Grasp | None, handle: HandleView | None, p_WG: np.ndarray,
                 opening: float) -> Grasp | None:
    """The grasp after one look of the wrist camera. A grasp begins when the fingers hold a tool of the record
    whose handle the camera sees between them, and lasts while the fingers stay closed on that handle's width.
    The camera's view of the handle places it across x, and along x when it shows the handle's end; otherwise
    the tool keeps its place relative to the gripper (where it lay when the grasp began)."""
    gap = opening - FINGERTIP_OVERLAP
    if grasp is not None:
        tool = record.by_id(grasp.tool_id) if grasp.tool_id in {o.id for o in record.objects} else None
        if tool is None or abs(gap - tool.handle.width_y) > GRIP_TOLERANCE:
            return None
    elif handle is not None:
        band = handle.box
        tools = [o for o in record.of_kind("tool")
                 if abs(o.handle.width_y - band.width_y) < GRIP_TOLERANCE and abs(gap - band.width_y) < GRIP_TOLERANCE
                 and o.part_in_world(o.handle).x_min < p_WG[0] < o.part_in_world(o.handle).x_max]
        if not tools:
            return None
        tool = min(tools, key=lambda o: abs(o.pose.y - band.center[1]))
        grasp = Grasp(tool.id, (tool.pose.x - p_WG[0], tool.pose.y - p_WG[1]))
    else:
        return None
    if handle is None:
        return grasp
    band, x = handle.box, p_WG[0] + grasp.offset[0]
    if handle.end_visible:
        # The band's end away from the gripper is the handle's end; its other end is where the gripper hides it.
        half = tool.handle.width_x / 2
        x = band.x_min + half if abs(band.x_min - p_WG[0]) > abs(band.x_max - p_WG[0]) else band.x_max - half
    return Grasp(grasp.tool_id, (x - p_WG[0], band.center[1] - p_WG[1]))


# ----------------------------------------------------------------------------------------------------------------
# The record: detections become objects with ids that stay the same from one look to the next.

MATCH_DISTANCE = 0.08  # a detection whose centre is within this of an object of the last record is that object
MIN_BRIGHTNESS = 60.0  # median grey level below which an image is too dark to be trusted


def to_object(detection: Detection, object_id: str) -> DetectedObject:
    """The record's object for a detection (its frame and its boxes in that frame)."""
    parts = detection.parts
    return DetectedObject.square_to_world(detection.kind, object_id, detection.box,
                                          handle=None if parts is None else parts.handle,
                                          hooks=() if parts is None else parts.hooks, free_space=detection.free_space)


def _distance(a: Box2, b: Box2) -> float:
    return math.dist(a.center, b.center)


def assign_ids(previous: tuple[DetectedObject, ...], view: View) -> list[tuple[Detection, str]]:
    """Every detection of a view with its id. The cube is `cube`, the tube `tube`. A tool takes the id of the
    nearest tool of the last record within MATCH_DISTANCE, or else a new one: tools are numbered tool_1, tool_2,
    ... in the order in which they are first seen, and among those first seen together from the robot's left
    to its right (decreasing y), then front to back."""
    labelled = [(d, d.kind) for d in view.detections if d.kind != "tool"]
    tools = view.of_kind("tool")
    old_tools = [o for o in previous if o.kind == "tool"]
    pairs = sorted((_distance(d.box, o.world_box()), k, o.id) for k, d in enumerate(tools) for o in old_tools)
    ids: dict[int, str] = {}
    for distance, k, object_id in pairs:
        if distance < MATCH_DISTANCE and k not in ids and object_id not in ids.values():
            ids[k] = object_id
    number = max((_tool_number(o.id) for o in old_tools), default=0)
    for k in sorted(set(range(len(tools))) - set(ids), key=lambda k: (-tools[k].box.center[1], tools[k].box.center[0])):
        number += 1
        ids[k] = f"tool_{number}"
    return labelled + [(tools[k], ids[k]) for k in range(len(tools))]


def _tool_number(object_id: str) -> int:
    suffix = object_id.rsplit("_", 1)[-1]
    return int(suffix) if suffix.isdigit() else 0


def merged_objects(previous: tuple[DetectedObject, ...], view: View, keep: str | None = None) -> tuple[
        DetectedObject, ...]:
    """The objects of the last record updated with what a view shows (ids by `assign_ids`). Objects not seen
    keep their last place: the arm hides them, or the tool is in the tube. The tool `keep` (the one in the
    gripper) is left as it is."""
    by_id = {o.id: o for o in previous}
    for detection, object_id in assign_ids(previous, view):
        if object_id != keep:
            by_id[object_id] = to_object(detection, object_id)
    return tuple(sorted(by_id.values(), key=_record_order))


def _record_order(o: DetectedObject):
    """Cube, tube, then tools by number."""
    return (("cube", "tube", "tool").index(o.kind), _tool_number(o.id), o.id)


def world_record(previous: PrimitiveStates, view: View, time: float, held: str | None = None) -> PrimitiveStates:
    """The record after a look of the global camera, or a flagged empty one when the image cannot be trusted: too
    dark, or (before anything is known) without the cube or the tube, which every scene has."""
    if view.brightness < MIN_BRIGHTNESS:
        return PrimitiveStates(time, valid=False, reason=f"too dark: the global camera's image has a median grey "
                                                         f"level of {view.brightness:.0f}, below {MIN_BRIGHTNESS:.0f}")
    if not previous.valid:
        missing = [kind for kind in ("tube", "cube") if not view.of_kind(kind)]
        if missing:
            return PrimitiveStates(time, valid=False, reason=f"no {' and no '.join(missing)} found in the global "
                                                             f"camera's image")
    objects = merged_objects(previous.objects if previous.valid else (), view, keep=held)
    return PrimitiveStates(time, objects, held_tool=held if held in {o.id for o in objects} else None)


def wrist_record(previous: PrimitiveStates, grasp: Grasp | None, rgb: np.ndarray, camera: CameraModel,
                 X_WC: RigidTransform, p_WG: np.ndarray, opening: float, knowledge: Knowledge,
                 time: float) -> tuple[PrimitiveStates, Grasp | None]:
    """The record and the grasp after a look of the wrist camera (posed at X_WC, the gripper at p_WG, the
    fingers' joints `opening` apart): objects it sees whole replace their boxes from the global camera, and the
    tool in the gripper goes where the gripper takes it. The search for a held handle runs only while the
    fingers are as far apart as some tool's handle is wide."""
    objects = previous.objects
    handle = None
    if float(np.median(grey_of(rgb))) >= MIN_BRIGHTNESS:
        objects = merged_objects(objects, detect_objects(rgb, camera, X_WC, knowledge),
                                 keep=grasp.tool_id if grasp is not None else None)
        gap = opening - FINGERTIP_OVERLAP
        if any(abs(gap - o.handle.width_y) < GRIP_TOLERANCE for o in objects if o.kind == "tool"):
            handle = held_handle(rgb, camera, X_WC, p_WG, knowledge)
    record = PrimitiveStates(time, objects)
    grasp = follow_grasp(record, grasp, handle, p_WG, opening)
    if grasp is None:
        return record, None
    tool = moved_tool(record.by_id(grasp.tool_id), (p_WG[0] + grasp.offset[0], p_WG[1] + grasp.offset[1]))
    return PrimitiveStates(time, tuple(tool if o.id == tool.id else o for o in objects), held_tool=tool.id), grasp


def checked_rgb(image, camera: CameraModel, port: str) -> np.ndarray:
    """The RGB pixels of an image from `port`, which must be an ImageRgba8U of the scenario camera's size."""
    if not isinstance(image, ImageRgba8U):
        raise ValueError(f"{port}: expected an ImageRgba8U (8-bit RGBA) image, got {type(image).__name__}")
    if (image.width(), image.height()) != (camera.width, camera.height):
        raise ValueError(f"{port}: expected a {camera.width}x{camera.height} image (the scenario's camera), "
                         f"got {image.width()}x{image.height()}")
    return image.data[:, :, :3]


# ----------------------------------------------------------------------------------------------------------------
# The system.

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
    often each is looked through (Hz), `knowledge` what is known of the scene, `fk_plant` a plant with Baxter for
    the forward kinematics of the wrist camera and the gripper.

    Rendering is paid for only when a camera is looked at: a periodic update at each camera's rate
    evaluates that camera's image and stores the new record in the abstract state; the output copies it. The
    global camera gives the state of the world (the cube, the tube and the tools); the wrist camera, when it sees
    an object whole (the hand above it), refines it, and it follows the tool in the gripper (`held_tool`).
    A forced unrestricted update looks with both cameras at once (for tests and snapshots).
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
        self._grasp = self.DeclareAbstractState(AbstractValue.Make(NO_GRASP))
        self.DeclarePeriodicUnrestrictedUpdateEvent(1.0 / global_rate, 0.0, self._look_globally)
        self.DeclarePeriodicUnrestrictedUpdateEvent(1.0 / wrist_rate, 0.0, self._look_from_wrist)
        self.DeclareForcedUnrestrictedUpdateEvent(self._look_with_both)
        self.DeclareStateOutputPort("primitive_states", self._record)

    def _look_with_both(self, context, state) -> EventStatus:
        self._look_globally(context, state)
        return self._look_from_wrist(context, state)

    # Simultaneous updates share `state`: each reads what the one before it wrote.
    def _look_globally(self, context, state) -> EventStatus:
        rgb = checked_rgb(self._global_image.Eval(context), self._global_camera, "global_camera.rgb_image")
        view = detect_objects(rgb, self._global_camera, self._X_WGlobal, self._knowledge)
        previous = state.get_abstract_state(self._record).get_value()
        grasp = state.get_abstract_state(self._grasp).get_value()
        held = grasp.tool_id if grasp is not None else None
        record = world_record(previous, view, context.get_time(), held)
        state.get_mutable_abstract_state(self._record).set_value(record)
        if not record.valid:
            state.get_mutable_abstract_state(self._grasp).set_value(NO_GRASP)
        return EventStatus.Succeeded()

    def _look_from_wrist(self, context, state) -> EventStatus:
        previous = state.get_abstract_state(self._record).get_value()
        if not previous.valid:
            return EventStatus.DidNothing()  # the wrist camera refines the world the global camera gives
        rgb = checked_rgb(self._wrist_image.Eval(context), self._wrist_camera, "wrist_camera.rgb_image")
        q = self._baxter_state.Eval(context)[:self._plant.num_positions()]
        self._plant.SetPositions(self._plant_context, q)
        X_WC = self._camera_frame.CalcPoseInWorld(self._plant_context)
        p_WG = self._gripper_frame.CalcPoseInWorld(self._plant_context).translation()
        opening = float(q[self._fingers[0]] - q[self._fingers[1]])
        record, grasp = wrist_record(previous, state.get_abstract_state(self._grasp).get_value(), rgb,
                                     self._wrist_camera, X_WC, p_WG, opening, self._knowledge, context.get_time())
        state.get_mutable_abstract_state(self._record).set_value(record)
        state.get_mutable_abstract_state(self._grasp).set_value(grasp)
        return EventStatus.Succeeded()
