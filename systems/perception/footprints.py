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

import dataclasses
import functools
import math
from dataclasses import dataclass

import cv2
import numpy as np

from systems.messages import Box2, Pose2, wrap_angle
from systems.perception.camera import Rays

POLYGON_TOLERANCE = 0.002  # polygon approximation in the table plane (m)
FOOTPRINT_CELL = 0.002  # the raster's cell (m): it finds the parts, whose sides are measured on the polygons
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
# An outline is straight where its chord over CHORD points either way is within AXIS_TOLERANCE (degrees) of its
# sides' direction; a straight run of at least MIN_RUN points is (part of) a side.
CHORD = 4
AXIS_TOLERANCE = 10.0
MIN_RUN = 8


# ----------------------------------------------------------------------------------------------------------------
# The object's frame.

def axis_direction(outline: np.ndarray) -> float:
    """The direction of an outline's sides (radians, modulo a quarter turn, in [-pi/4, pi/4)): of the outline's
    points in the table plane (N x 2, dense and in order: every pixel of it). Where the outline runs straight, along
    or across the sides' rough direction (the chord over CHORD points either way is within AXIS_TOLERANCE of it),
    it is on a side; corners, cut corners and the lean of side faces are not. The straight runs are fitted
    together with lines of one direction, each through its own points (turned by quarter turns onto the others):
    a long run weighs more, and a run with a pixel's step in it (where a side face too thin to see shades the edge)
    cannot tilt the others."""
    n = len(outline)
    if n < 2 * CHORD + MIN_RUN:
        return 0.0
    wrapped = np.concatenate([outline[-CHORD:], outline, outline[:CHORD]])
    chords = wrapped[2 * CHORD:] - wrapped[:-2 * CHORD]
    angles = np.arctan2(chords[:, 1], chords[:, 0])
    rough = float(np.angle(np.exp(4j * angles).sum())) / 4
    quarters = (angles - rough) / (math.pi / 2)
    nearest = np.round(quarters)
    straight = np.abs(quarters - nearest) < AXIS_TOLERANCE / 90.0
    along = nearest.astype(int) % 2 == 0  # along the rough direction, or across it
    # Runs: consecutive straight points, all along or all across.
    label = np.where(straight, along, 2)
    run = np.cumsum(np.concatenate([[True], label[1:] != label[:-1]]))[straight]
    points, along = outline[straight] - outline[0], along[straight]
    # Each run's scatter about its own mean, (s_xx - s_yy, 2 s_xy): the direction of its line at twice its angle;
    # a run across the rough direction points the other way there, so it counts negated.
    x, y = points[:, 0], points[:, 1]
    count, sx, sy, sxx, syy, sxy = (np.bincount(run, w) for w in (None, x, y, x * x, y * y, x * y))
    used = count >= MIN_RUN
    if not used.any():
        return float(_quarter_offset(rough, 0.0))
    sign = np.where(np.bincount(run, along) > 0, 1.0, -1.0)[used]
    count, sx, sy = count[used], sx[used], sy[used]
    cosine = sign @ ((sxx[used] - sx * sx / count) - (syy[used] - sy * sy / count))
    sine = sign @ (2 * (sxy[used] - sx * sy / count))
    return float(_quarter_offset(rough + _quarter_offset(0.5 * math.atan2(sine, cosine), rough), 0.0))


def _quarter_mean(angles: np.ndarray, weights: np.ndarray) -> float:
    """The weighted mean of directions modulo a quarter turn, in [-pi/4, pi/4)."""
    mean = math.atan2(float(np.sum(weights * np.sin(4 * angles))), float(np.sum(weights * np.cos(4 * angles)))) / 4
    return mean if mean < math.pi / 4 else mean - math.pi / 2


def _quarter_offset(angles, reference: float):
    """How far directions are from `reference`, modulo a quarter turn (radians, in [-pi/4, pi/4))."""
    return (np.asarray(angles) - reference + math.pi / 4) % (math.pi / 2) - math.pi / 4


def object_frame(outline: np.ndarray, polygon: np.ndarray) -> tuple[Pose2, float, float]:
    """A frame for an object whose outline on the table plane is `outline` (dense, in order) and `polygon` (its
    vertices): its axes along the object's sides (`axis_direction`), x along the longer extent, its origin at the
    middle of the polygon's extent; and the polygon's length and width along those axes."""
    alpha = axis_direction(outline)
    c, s = math.cos(alpha), math.sin(alpha)
    along, across = polygon @ (c, s), polygon @ (-s, c)
    middle = (along.min() + along.max()) / 2 * np.array([c, s]) + (across.min() + across.max()) / 2 * np.array([-s, c])
    length, width = float(np.ptp(along)), float(np.ptp(across))
    if length >= width:
        return Pose2(float(middle[0]), float(middle[1]), wrap_angle(alpha)), length, width
    return Pose2(float(middle[0]), float(middle[1]), wrap_angle(alpha + math.pi / 2)), width, length


def rectangle_frame(polygon: np.ndarray) -> tuple[Pose2, float, float]:
    """A frame for a small convex object whose outline on the table plane is the polygon `polygon`: at the centre
    of its minimum-area rectangle, x along the rectangle's longer side; and the rectangle's length and width."""
    (x, y), (w, h), angle = cv2.minAreaRect(np.asarray(polygon, np.float32))
    yaw = math.radians(angle) if w >= h else math.radians(angle) + math.pi / 2
    return Pose2(float(x), float(y), wrap_angle(yaw)), float(max(w, h)), float(min(w, h))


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
    # The polygons (in F) it is the intersection (inner) or union (outer) of: its sides, measured exactly.
    polygons: tuple[np.ndarray, ...] = ()
    combine: str = "inner"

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
        return dataclasses.replace(self, mask=mask[cells:-cells, cells:-cells].view(bool))

    def largest_outline(self) -> np.ndarray | None:
        """The contour (in cells) of the largest region."""
        contours, _ = cv2.findContours(self.mask.view(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        return max(contours, key=cv2.contourArea) if contours else None

    def polygon(self, contour: np.ndarray, tolerance: float = POLYGON_TOLERANCE, square: bool = True) -> np.ndarray:
        """A contour of the raster (in cells) as a polygon simplified to `tolerance`, in F (metres); `square`: with
        its corners squared (`square_corners`: for a shape whose sides run along F's axes)."""
        polygon = cv2.approxPolyDP(contour, tolerance / self.cell, True).reshape(-1, 2).astype(float)
        polygon = np.column_stack([self.columns_x(polygon[:, 0] + 0.5), self.rows_y(polygon[:, 1] + 0.5)])
        return square_corners(polygon, CUT_CORNER) if square else polygon

    def outline(self, tolerance: float = POLYGON_TOLERANCE, square: bool = True) -> np.ndarray:
        """The polygon of the largest region, simplified to `tolerance`, in F (metres)."""
        largest = self.largest_outline()
        return np.zeros((0, 2)) if largest is None else self.polygon(largest, tolerance, square)

    @property
    def area(self) -> float:
        return float(np.count_nonzero(self.mask)) * self.cell ** 2

    def spans(self, along: str, at, around) -> tuple[np.ndarray, np.ndarray]:
        """Where the footprint's polygons bound it exactly, along lines of F: along y (the lines x = at) or along x
        (y = at); on each line the stretch of the footprint that holds the coordinate `around` (one for all lines
        or one per line), as (low, high) arrays, NaN where there is none."""
        fixed = 0 if along == "y" else 1  # the coordinate the lines fix
        start, step = self._sides
        line = np.atleast_1d(np.asarray(at, float))[None, :, None]  # 1 x K x 1, against P x 1 x E sides
        a, da = start[:, None, :, fixed], step[:, None, :, fixed]
        crosses = (a <= line) != (a + da <= line)
        where = start[:, None, :, 1 - fixed] + (line - a) / np.where(crosses, da, 1.0) * step[:, None, :, 1 - fixed]
        where = np.where(crosses, where, np.nan)
        around = np.broadcast_to(np.asarray(around, float), line.shape[1:2])[None, :, None]
        below = where <= around
        # Inside between the nearest crossings below and above `around` when an odd number is below it.
        low = np.max(np.where(below, where, -np.inf), axis=2)
        high = np.min(np.where(below | np.isnan(where), np.inf, where), axis=2)
        inside = (np.count_nonzero(below, axis=2) % 2 == 1) & np.isfinite(high)
        low, high = np.where(inside, low, np.nan), np.where(inside, high, np.nan)
        if self.combine == "inner":
            return low.max(axis=0), high.min(axis=0)
        return low.min(axis=0), high.max(axis=0)

    @functools.cached_property
    def _sides(self) -> tuple[np.ndarray, np.ndarray]:
        """The polygons' sides: where each starts, and where it goes (P x E x 2 each)."""
        polygons = np.stack(self.polygons)
        return polygons, np.roll(polygons, -1, axis=1) - polygons


def rasterize(polygons: list[np.ndarray], combine: str, frame: Pose2, cell: float = FOOTPRINT_CELL) -> Footprint:
    """The intersection (`combine="inner"`, a solid's footprint) or the union (`"outer"`, a hole's) of polygons
    given in the frame `frame`."""
    # The intersection lies within any of the polygons.
    everything = polygons[0] if combine == "inner" else np.concatenate(polygons)
    x0, y0 = everything.min(axis=0) - 2 * cell
    x1, y1 = everything.max(axis=0) + 2 * cell
    shape = (int(math.ceil((y1 - y0) / cell)) + 1, int(math.ceil((x1 - x0) / cell)) + 1)
    shift = 4  # fillPoly's fixed point bits: sub-cell vertices
    layers = []
    for polygon in polygons:
        layer = np.zeros(shape, np.uint8)
        vertices = np.round((polygon - (x0, y0)) * ((1 << shift) / cell) - 0.5 * (1 << shift)).astype(np.int32)
        cv2.fillPoly(layer, [vertices], 1, lineType=cv2.LINE_8, shift=shift)
        layers.append(layer)
    mask = layers[0]
    for layer in layers[1:]:
        mask = cv2.bitwise_and(mask, layer) if combine == "inner" else cv2.bitwise_or(mask, layer)
    return Footprint(mask.view(bool), float(x0), float(y0), frame, cell, tuple(polygons), combine)


def footprint_of(rays: Rays, z_low: float, z_high: float, frame: Pose2, combine: str = "inner",
                 cleaning: float = CLEANING, cell: float = FOOTPRINT_CELL) -> Footprint | None:
    """The footprint, in the frame `frame`, of a prism between heights z_low and z_high whose silhouette (or, for
    a hole, whose visible floor) is the contour the `rays` go through, cleaned of details narrower than
    `cleaning`, on a raster of `cell`."""
    if rays.misses(z_low) or rays.misses(z_high):
        return None
    c, s = math.cos(frame.yaw), math.sin(frame.yaw)
    to_frame = np.array([[c, -s], [s, c]])
    polygons = [(rays.at(z) - (frame.x, frame.y)) @ to_frame for z in (z_low, z_high)]
    return rasterize(polygons, combine, frame, cell).cleaned(cleaning)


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
