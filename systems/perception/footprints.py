"""Footprints: where an object stands on the table, from its outline in an image, exact under perspective.

A prism seen from above shows its top face and the side faces that look towards the camera, so its silhouette is
larger than its footprint. Projected from the camera onto the plane of the object's base and onto the plane of its
top face, the silhouette gives, on every side, one exact bound and one too large (seen from the camera, a plane's
copy at another height is the same shape scaled about the point below the camera), so the footprint is the
intersection of the two projections: each bound is the inner one. A hole seen through an opening (the tube's floor
between its walls) is the other way round: the union.

The projections are rasterized in the object's own frame (`object_frame`: its axes along its sides, found from the
straight runs of its outline), so that the footprint's sides run along the raster's rows and columns: cleaning it
of the edge's wavering keeps its corners, and its boxes are read off the raster as they are in the object's frame.
Then the polygon of the footprint and its shape features (Algorithm 1, step 6: vertices, area, perimeter, angles,
convexity, extents), in that frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from pydrake.math import RigidTransform

from systems.messages import Box2, Pose2, wrap_angle
from systems.perception.camera import CameraModel, pixels_to_plane

POLYGON_TOLERANCE = 0.002  # polygon approximation in the table plane (m)
FOOTPRINT_CELL = 0.0005  # the raster's cell (m)
CLEANING = 0.005  # footprints are cleaned of details narrower than this (m)
# A right angle within this tolerance (degrees) counts as one.
ANGLE_TOLERANCE = 20.0
# A side of a polygon within this angle (degrees) of the frame's x or y runs along it; a short one further off is a
# corner cut off by smoothing.
SIDE_TOLERANCE = 12.0
# The longest such cut: smoothing cuts a pixel or two, and at an inner corner of a footprint the two projections
# of the silhouette overlap in a sliver (about the object's height times its distance from the camera's axis over
# the camera's height).
CUT_CORNER = 0.015
# A straight run of an outline within this angle (degrees) of the object's axes is one of its sides.
AXIS_TOLERANCE = 5.0


# ----------------------------------------------------------------------------------------------------------------
# The object's frame.

def axis_direction(outline: np.ndarray, tolerance: float) -> float:
    """The direction of an outline's sides (radians, modulo a quarter turn, in [-pi/4, pi/4)): of the outline in
    the table plane (N x 2, in order), whose straight runs are found by a polygon approximation to `tolerance`
    (m). The runs near the sides' direction (short slanted ones are a corner cut off or the lean of a side face)
    are fitted together with lines of one direction, each through its own points (turned by quarter turns onto
    the others): a long run weighs more, and a run with a pixel's step in it (where a side face too thin to see
    shades the edge) cannot tilt the others."""
    points = np.asarray(outline, np.float64).reshape(-1, 2)
    polygon = cv2.approxPolyDP(points.astype(np.float32), tolerance, True).reshape(-1, 2).astype(float)
    if len(polygon) < 2:
        return 0.0
    sides = np.roll(polygon, -1, axis=0) - polygon
    lengths = np.linalg.norm(sides, axis=1)
    angles = np.arctan2(sides[:, 1], sides[:, 0])
    rough = _quarter_mean(angles, lengths)
    scatter = np.zeros((2, 2))
    for start, side, length, angle in zip(polygon, sides, lengths, angles, strict=True):
        if length < 4 * tolerance or abs(_quarter_offset(angle, rough)) >= math.radians(AXIS_TOLERANCE):
            continue
        u = side / length
        relative = points - start
        along, across = relative @ u, relative @ np.array([-u[1], u[0]])
        run = points[(np.abs(across) <= tolerance) & (along > 2 * tolerance) & (along < length - 2 * tolerance)]
        if len(run) < 5:
            continue
        run = run - run.mean(axis=0)
        for _ in range(round((angle - rough) / (math.pi / 2)) % 4):
            run = np.column_stack([run[:, 1], -run[:, 0]])  # a quarter turn clockwise
        scatter += run.T @ run
    if not scatter.any():
        return rough
    fitted = 0.5 * math.atan2(2 * scatter[0, 1], scatter[0, 0] - scatter[1, 1])
    return rough + float(_quarter_offset(fitted, rough))


def _quarter_mean(angles: np.ndarray, weights: np.ndarray) -> float:
    """The weighted mean of directions modulo a quarter turn, in [-pi/4, pi/4)."""
    mean = math.atan2(float(np.sum(weights * np.sin(4 * angles))), float(np.sum(weights * np.cos(4 * angles)))) / 4
    return mean if mean < math.pi / 4 else mean - math.pi / 2


def _quarter_offset(angles, reference: float):
    """How far directions are from `reference`, modulo a quarter turn (radians, in [-pi/4, pi/4))."""
    return (np.asarray(angles) - reference + math.pi / 4) % (math.pi / 2) - math.pi / 4


def object_frame(outline: np.ndarray, tolerance: float = POLYGON_TOLERANCE) -> Pose2:
    """A frame for an object whose outline in the table plane is `outline`: its axes along the object's sides,
    x along the longer extent, its origin at the middle of the outline's extent."""
    points = np.asarray(outline, float).reshape(-1, 2)
    alpha = axis_direction(points, tolerance)
    c, s = math.cos(alpha), math.sin(alpha)
    along, across = points @ (c, s), points @ (-s, c)
    middle = (along.min() + along.max()) / 2 * np.array([c, s]) + (across.min() + across.max()) / 2 * np.array([-s, c])
    yaw = alpha if np.ptp(along) >= np.ptp(across) else alpha + math.pi / 2
    return Pose2(float(middle[0]), float(middle[1]), wrap_angle(yaw))


# ----------------------------------------------------------------------------------------------------------------
# The raster.

@dataclass(frozen=True)
class Footprint:
    """A region of the table plane as a raster in the frame `frame` (X_WF): cell (row, col) is the square at
    (x0 + col * cell, y0 + row * cell) of F, of side `cell`."""

    mask: np.ndarray
    x0: float
    y0: float
    frame: Pose2
    cell: float = FOOTPRINT_CELL

    def columns_x(self, cols) -> np.ndarray:
        return self.x0 + np.asarray(cols, float) * self.cell

    def rows_y(self, rows) -> np.ndarray:
        return self.y0 + np.asarray(rows, float) * self.cell

    def box(self) -> Box2 | None:
        """The box around the region, in F."""
        cols, rows = np.flatnonzero(self.mask.any(axis=0)), np.flatnonzero(self.mask.any(axis=1))
        if len(rows) == 0:
            return None
        return Box2(float(self.columns_x(cols[0])), float(self.rows_y(rows[0])),
                    float(self.columns_x(cols[-1] + 1)), float(self.rows_y(rows[-1] + 1)))

    def cleaned(self, size: float) -> Footprint:
        """The footprint closed, then opened, by a square of side `size`: notches and spikes narrower than that
        (the edge's place wavers by a pixel or two along a boundary, more where thin faces meet) go, while
        rectangles square to F and their unions, outer and inner corners alike, stay exactly as they are."""
        cells = 2 * int(round(size / self.cell / 2)) + 1  # odd, so that the square is centred
        kernel = np.ones((cells, cells), np.uint8)
        mask = cv2.copyMakeBorder(self.mask.view(np.uint8), cells, cells, cells, cells, cv2.BORDER_CONSTANT,
                                  value=0)
        mask = cv2.morphologyEx(cv2.morphologyEx(mask, cv2.MORPH_CLOSE, kernel), cv2.MORPH_OPEN, kernel)
        return Footprint(mask[cells:-cells, cells:-cells].view(bool), self.x0, self.y0, self.frame, self.cell)

    def largest_outline(self, hull: bool = False) -> np.ndarray | None:
        contours, _ = cv2.findContours(self.mask.view(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        if not contours:
            return None
        largest = max(contours, key=cv2.contourArea)
        return cv2.convexHull(largest) if hull else largest

    def outline(self, tolerance: float = POLYGON_TOLERANCE, hull: bool = False) -> np.ndarray:
        """The polygon of the largest region (or its convex hull), simplified to `tolerance`, in F (metres)."""
        largest = self.largest_outline(hull)
        if largest is None:
            return np.zeros((0, 2))
        polygon = cv2.approxPolyDP(largest, tolerance / self.cell, True).reshape(-1, 2).astype(float)
        polygon = np.column_stack([self.columns_x(polygon[:, 0] + 0.5), self.rows_y(polygon[:, 1] + 0.5)])
        return square_corners(polygon, CUT_CORNER)

    @property
    def area(self) -> float:
        return float(np.count_nonzero(self.mask)) * self.cell ** 2

    def solidity(self) -> float:
        """The area over the area of the convex hull: 1 for a convex region."""
        largest = self.largest_outline()
        if largest is None:
            return 0.0
        return float(cv2.contourArea(largest) / max(cv2.contourArea(cv2.convexHull(largest)), 1e-9))


def rasterize(polygons: list[np.ndarray], combine: str, frame: Pose2, cell: float = FOOTPRINT_CELL) -> Footprint:
    """The intersection (`combine="inner"`, a solid's footprint) or the union (`"outer"`, a hole's) of polygons
    given in the frame `frame`."""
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
    return Footprint(mask.view(bool), float(x0), float(y0), frame, cell)


def footprint_of(points: np.ndarray, camera: CameraModel, X_WC: RigidTransform, z_low: float, z_high: float,
                 frame: Pose2, combine: str = "inner", cleaning: float = CLEANING) -> Footprint | None:
    """The footprint, in the frame `frame`, of a prism between heights z_low and z_high whose silhouette (or, for
    a hole, whose visible floor) is the contour `points` (pixel indices), cleaned of details narrower than
    `cleaning`."""
    to_frame = frame.inverse()
    polygons = [to_frame.apply(pixels_to_plane(points, camera, X_WC, z)) for z in (z_low, z_high)]
    if any(np.isnan(p).any() for p in polygons):
        return None
    return rasterize(polygons, combine, frame).cleaned(cleaning)


# ----------------------------------------------------------------------------------------------------------------
# Algorithm 1, step 6: the shape of a footprint's polygon.

@dataclass(frozen=True)
class ShapeFeatures:
    """The paper's contour properties, in the table plane: the polygon's vertices, the area (m^2), the
    perimeter (m), the interior angles (degrees), convexity, and the extents along the frame's x and y (m)."""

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
    along the frame's x or y) with the corner itself."""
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
