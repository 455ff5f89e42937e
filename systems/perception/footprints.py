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
STRAIGHT = math.cos(math.radians(4 * AXIS_TOLERANCE))  # the 4th power's real part, within it
MIN_RUN = 8


# ----------------------------------------------------------------------------------------------------------------
# The object's frame.

def axis_directions(outlines: np.ndarray, starts) -> np.ndarray:
    """The direction of each outline's sides (radians, modulo a quarter turn, in [-pi/4, pi/4)): of outlines in
    the table plane given one after the other (N x 2 points, each outline dense and in order: every pixel of it;
    outline k starts at point starts[k]). All outlines at once, numpy's calls being what costs here.

    Where an outline runs straight, along or across its sides' rough direction (the chord over CHORD points either
    way is within AXIS_TOLERANCE of it), it is on a side; corners, cut corners and the lean of side faces are not.
    The straight runs are fitted together with lines of one direction, each through its own points (turned by
    quarter turns onto the others): a long run weighs more, and a run with a pixel's step in it (where a side face
    too thin to see shades the edge) cannot tilt the others.

    Points and directions are complex numbers: a direction squared says whether it runs along or across another
    (they point opposite ways then), and to the 4th power how far it is from it modulo a quarter turn."""
    points = np.ascontiguousarray(outlines, float).view(complex).ravel()
    starts = np.asarray(starts, int)
    n = len(points)
    lengths = np.diff(np.append(starts, n))
    outline = np.repeat(np.arange(len(starts)), lengths)  # of each point
    first, length = starts[outline], lengths[outline]
    along_outline = np.arange(n) - first
    chords = points[first + (along_outline + CHORD) % length] - points[first + (along_outline - CHORD) % length]
    squared = chords * chords
    squared /= np.abs(squared) + 1e-300  # unit directions, squared
    rough = np.angle(np.add.reduceat(squared * squared, starts)) / 4
    relative = squared * np.exp(-2j * rough)[outline]  # squared, turned by the rough direction
    along = relative.real > 0.0
    straight = (relative * relative).real > STRAIGHT
    # Runs: consecutive straight points of an outline, all along or all across.
    label = np.where(straight, along, 2)
    changes = np.empty(n, bool)
    np.not_equal(label[1:], label[:-1], out=changes[1:])
    changes[starts] = True
    runs = np.flatnonzero(changes[straight])
    directions = _quarter_offset(rough, 0.0)
    if len(runs):
        # Each run's scatter about its own mean: the sum of its points' squares (about the mean), whose angle is
        # twice its line's direction; a run across the rough direction points the other way there, so it counts
        # negated.
        z = (points - points[first])[straight]
        counts = np.diff(np.append(runs, len(z)))
        used = counts >= MIN_RUN
        sums, squares = np.add.reduceat(z, runs), np.add.reduceat(z * z, runs)
        sign = np.where(along[straight][runs], 1.0, -1.0) * used  # 0 for a run too short to count
        scatter = sign * (squares - sums * sums / counts)
        of_run = outline[straight][runs]
        total = np.bincount(of_run, scatter.real, len(starts)) + 1j * np.bincount(of_run, scatter.imag, len(starts))
        fitted = np.bincount(of_run, used, len(starts)) > 0
        directions = np.where(fitted, _quarter_offset(rough + _quarter_offset(0.5 * np.angle(total), rough), 0.0),
                              directions)
    return np.where(lengths < 2 * CHORD + MIN_RUN, 0.0, directions)


def _quarter_offset(angles, reference):
    """How far directions are from `reference`, modulo a quarter turn (radians, in [-pi/4, pi/4))."""
    return (angles - reference + math.pi / 4) % (math.pi / 2) - math.pi / 4


def object_frame(alpha: float, polygon: np.ndarray) -> tuple[Pose2, float, float]:
    """A frame for an object whose sides run along the direction alpha (modulo a quarter turn: `axis_directions`)
    and whose outline on the table plane is the polygon `polygon` (its vertices): x along the longer extent, its
    origin at the middle of the polygon's extent; and the polygon's length and width along those axes."""
    c, s = math.cos(alpha), math.sin(alpha)
    turned = polygon @ np.array([[c, -s], [s, c]])  # along and across the axes
    (along_min, across_min), (along_max, across_max) = turned.min(axis=0).tolist(), turned.max(axis=0).tolist()
    along, across = (along_min + along_max) / 2, (across_min + across_max) / 2
    x, y = along * c - across * s, along * s + across * c
    length, width = along_max - along_min, across_max - across_min
    if length >= width:
        return Pose2(x, y, wrap_angle(alpha)), length, width
    return Pose2(x, y, wrap_angle(alpha + math.pi / 2)), width, length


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

    def box(self) -> Box2 | None:
        """The box around the region, in F."""
        col, row, cols, rows = cv2.boundingRect(self.mask.view(np.uint8))
        if rows == 0:
            return None
        return Box2(self.x0 + col * self.cell, self.y0 + row * self.cell, self.x0 + (col + cols) * self.cell,
                    self.y0 + (row + rows) * self.cell)

    def largest_outline(self) -> np.ndarray | None:
        """The contour (in cells) of the largest region."""
        contours, _ = cv2.findContours(self.mask.view(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        return max(contours, key=cv2.contourArea) if contours else None

    def polygon(self, contour: np.ndarray, tolerance: float = POLYGON_TOLERANCE, square: bool = True) -> np.ndarray:
        """A contour of the raster (in cells) as a polygon simplified to `tolerance`, in F (metres); `square`: with
        its corners squared (`square_corners`: for a shape whose sides run along F's axes)."""
        polygon = cv2.approxPolyDP(contour, tolerance / self.cell, True).reshape(-1, 2)
        polygon = (polygon + 0.5) * self.cell + (self.x0, self.y0)  # cells' centres, in F
        return square_corners(polygon, CUT_CORNER) if square else polygon

    def outline(self, tolerance: float = POLYGON_TOLERANCE, square: bool = True) -> np.ndarray:
        """The polygon of the largest region, simplified to `tolerance`, in F (metres)."""
        largest = self.largest_outline()
        return np.zeros((0, 2)) if largest is None else self.polygon(largest, tolerance, square)

    @property
    def area(self) -> float:
        return float(np.count_nonzero(self.mask)) * self.cell ** 2

    @functools.cached_property
    def sides(self) -> np.ndarray:
        """The polygons' sides, for the lines x = c and y = c (`spans`): where each starts and ends across the
        lines, where it starts along them and its slope (along per across; 0 for a side along the lines, which
        crosses none): 4 x E x P x 2 (E sides of P polygons, then the lines x = c and y = c)."""
        start = np.array(self.polygons).transpose(1, 0, 2)
        end = np.concatenate([start[1:], start[:1]])
        step = end - start
        sides = np.zeros((4, *start.shape))
        sides[0], sides[1], sides[2] = start, end, start[..., ::-1]
        np.divide(step[..., ::-1], step, out=sides[3], where=step != 0)
        return sides

    def spans(self, lines_x, around_y: float, lines_y, around_x) -> tuple[np.ndarray, ...]:
        """Where the footprint's polygons bound it exactly, along lines of F: along y on the lines x = lines_x and
        along x on the lines y = lines_y; on each line the stretch of the footprint that holds the coordinate
        `around_y` (on the lines x = ...) or `around_x` (on the lines y = ...: one for all or one per line). All
        lines at once: (low_y, high_y, low_x, high_x) arrays, NaN where there is no stretch."""
        return measure_spans([(self, lines_x, around_y, lines_y, around_x)])[0]


def measure_spans(requests: list[tuple]) -> list[tuple[np.ndarray, ...]]:
    """Footprint.spans of several footprints of one kind (all solids', or all holes') at once: for each request
    (footprint, lines_x, around_y, lines_y, around_x), its (low_y, high_y, low_x, high_x). All in one pass of
    numpy (its calls, not its arithmetic, are what costs here): a flat face's one polygon stands for both of its
    projections, and polygons with fewer sides than the most get sides that cross no line.

    Per side (E), polygon (P) and line (K): where the side starts and ends across the line (a, a_end), where it
    starts along it and how far it goes per unit across (b, slope)."""
    if not requests:
        return []
    if len(requests) == 1:
        sides = requests[0][0].sides
    else:
        # Side by side, each footprint's polygons repeated to the most of any, padded with sides that are NaN.
        count = len(requests)
        most, layers = (max(footprint.sides.shape[k] for footprint, *_ in requests) for k in (1, 2))
        sides = np.full((4, most, layers, count, 2), np.nan)
        for k, (footprint, *_) in enumerate(requests):
            sides[:, :footprint.sides.shape[1], :, k] = footprint.sides
        sides = sides.reshape(4, most, layers, 2 * count)
    columns, line, around = [], [], []
    for k, (_, lines_x, around_y, lines_y, around_x) in enumerate(requests):
        columns += [2 * k] * len(lines_x) + [2 * k + 1] * len(lines_y)
        line += [*lines_x, *lines_y]
        around += [around_y] * len(lines_x) + (list(around_x) if isinstance(around_x, list | tuple | np.ndarray)
                                               else [around_x] * len(lines_y))
    a, a_end, b, slope = sides[..., columns]
    line, around = np.array(line), np.array(around)
    where = np.where((a <= line) != (a_end <= line), b + (line - a) * slope, np.nan)
    below = where <= around
    # Inside between the nearest crossings below and above `around` when an odd number is below it (a line
    # crosses a closed polygon an even number of times, so then there is one above).
    low = np.where(below, where, -np.inf).max(axis=0)
    high = np.where(where > around, where, np.inf).min(axis=0)
    outside = ~np.logical_xor.reduce(below, axis=0)
    low[outside] = high[outside] = np.nan
    if requests[0][0].combine == "inner":
        low, high = low.max(axis=0), high.min(axis=0)
    else:
        low, high = low.min(axis=0), high.max(axis=0)
    found, k = [], 0
    for _, lines_x, _, lines_y, _ in requests:
        m, n = k + len(lines_x), k + len(lines_x) + len(lines_y)
        found.append((low[k:m], high[k:m], low[m:n], high[m:n]))
        k = n
    return found


def rasterize(polygon_sets: list[list[np.ndarray]], frames: list[Pose2], combine: str, cell: float = FOOTPRINT_CELL,
              cleaning: float = 0.0) -> list[Footprint]:
    """The intersection (`combine="inner"`, a solid's footprint) or the union (`"outer"`, a hole's) of each set of
    polygons, given in its frame, cleaned of details narrower than `cleaning`: closed, then opened, by a square of
    that side. Notches and spikes narrower than that (the edge's place wavers by a pixel or two along a boundary,
    more where thin faces meet) go, while rectangles square to F and their unions, outer and inner corners alike,
    stay exactly as they are. Several footprints at once, side by side on one raster, each with a margin that the
    cleaning square does not cross: OpenCV's calls, not its pixels, are what costs here."""
    cells = 2 * int(round(cleaning / cell / 2)) + 1  # odd, so that the square is centred
    margin = (2 + cells) * cell
    shift = 4  # fillPoly's fixed point bits: sub-cell vertices
    one = 1 << shift
    layers = max(len(polygons) for polygons in polygon_sets)
    places, vertices, width = [], [[] for _ in range(layers)], 0
    for polygons in polygon_sets:
        # The intersection lies within any of the polygons.
        everything = polygons[0] if combine == "inner" else np.concatenate(polygons)
        (x0, y0), (x1, y1) = (everything.min(axis=0) - margin).tolist(), (everything.max(axis=0) + margin).tolist()
        shape = (int(math.ceil((y1 - y0) / cell)) + 1, int(math.ceil((x1 - x0) / cell)) + 1)
        fixed = np.round((np.array(polygons) - (x0, y0)) * (one / cell) - 0.5 * one).astype(np.int32)
        fixed[..., 0] += width * one  # this footprint's columns of the raster
        for k in range(layers):
            vertices[k].append(fixed[min(k, len(fixed) - 1)])
        places.append((x0, y0, width, shape))
        width += shape[1]
    height = max(shape[0] for *_, shape in places)
    mask = None
    for layer in vertices:
        layer = cv2.fillPoly(np.zeros((height, width), np.uint8), layer, 1, lineType=cv2.LINE_8, shift=shift)
        mask = layer if mask is None else cv2.bitwise_and(mask, layer) if combine == "inner" else \
            cv2.bitwise_or(mask, layer)
    if cells > 1:
        # Closing then opening: dilating, eroding twice (once by the square's double) and dilating.
        mask = cv2.dilate(cv2.erode(cv2.dilate(mask, square(cells)), square(2 * cells - 1)), square(cells))
    return [Footprint(mask[:rows, column:column + columns].view(bool), x0, y0, frame, cell, tuple(polygons), combine)
            for (x0, y0, column, (rows, columns)), frame, polygons in zip(places, frames, polygon_sets, strict=True)]


@functools.cache
def square(size: int) -> np.ndarray:
    """A square structuring element of side `size` (cells)."""
    return np.ones((size, size), np.uint8)


def footprints_of(rays: list[Rays], z_low: float, z_high: float, frames: list[Pose2], combine: str = "inner",
                  cleaning: float = CLEANING, cell: float = FOOTPRINT_CELL) -> list[Footprint | None]:
    """The footprints, each in its frame, of prisms between heights z_low and z_high whose silhouettes (or, for
    holes, whose visible floors) are the contours the `rays` go through, cleaned of details narrower than
    `cleaning`, on rasters of `cell` (None for one whose rays miss a plane). (A flat face, z_low = z_high, is its
    one projection.) All at once (`rasterize`)."""
    heights = (z_low, z_high) if z_low != z_high else (z_low,)
    seen = [k for k, contour in enumerate(rays) if not any(contour.misses(z) for z in heights)]
    polygon_sets = []
    for k in seen:
        frame = frames[k]
        c, s = math.cos(frame.yaw), math.sin(frame.yaw)
        to_frame, origin = np.array([[c, -s], [s, c]]), np.array([frame.x, frame.y])
        polygon_sets.append([(rays[k].at(z) - origin) @ to_frame for z in heights])
    found = dict(zip(seen, rasterize(polygon_sets, [frames[k] for k in seen], combine, cell, cleaning)
                     if seen else [], strict=True))
    return [found.get(k) for k in range(len(rays))]


def footprint_of(rays: Rays, z_low: float, z_high: float, frame: Pose2, combine: str = "inner",
                 cleaning: float = CLEANING, cell: float = FOOTPRINT_CELL) -> Footprint | None:
    """The footprint of one prism (`footprints_of`)."""
    return footprints_of([rays], z_low, z_high, [frame], combine, cleaning, cell)[0]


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
    """Features of a simple polygon given by its vertices (N x 2, metres), counter-clockwise or clockwise. (A
    footprint's polygon has a few vertices: plain Python is quicker than numpy for them.)"""
    p = [tuple(v) for v in np.asarray(polygon, dtype=float).reshape(-1, 2).tolist()]
    after = p[1:] + p[:1]
    area = abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(p, after, strict=True))) / 2
    perimeter = sum(math.dist(a, b) for a, b in zip(p, after, strict=True))
    angles = tuple(interior_angles(p))
    convex = len(p) >= 3 and all(a <= 180.0 + 1e-6 for a in angles)
    xs, ys = [x for x, _ in p], [y for _, y in p]
    return ShapeFeatures(len(p), area, perimeter, angles, convex, max(xs) - min(xs), max(ys) - min(ys))


def interior_angles(p: list[tuple[float, float]]) -> list[float]:
    """Interior angle at each vertex of a simple polygon (degrees; above 180 at reflex vertices, which turn
    against the polygon's orientation)."""
    before, after = p[-1:] + p[:-1], p[1:] + p[:1]
    orientation = -1.0 if sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(p, after, strict=True)) < 0 else 1.0
    angles = []
    for (xb, yb), (x, y), (xa, ya) in zip(before, p, after, strict=True):
        ux, uy, vx, vy = xb - x, yb - y, xa - x, ya - y
        cross = ux * vy - uy * vx
        inner = math.degrees(math.atan2(abs(cross), ux * vx + uy * vy))
        # The turn at the vertex, (p - before) x (after - p), is -cross.
        angles.append(360.0 - inner if -cross * orientation < 0 else inner)
    return angles


def square_corners(polygon: np.ndarray, short: float) -> np.ndarray:
    """Undoes what smoothing does to a polygon's corners: drops vertices on a straight line (the approximation
    keeps its starting point) and replaces a corner cut off by a short diagonal edge (every true side runs
    along the frame's x or y) with the corner itself."""
    p = [tuple(v) for v in np.asarray(polygon, float).tolist()]
    changed = True
    while changed and len(p) > 3:
        changed = False
        kept = [v for v, angle in zip(p, interior_angles(p), strict=True) if abs(angle - 180.0) >= ANGLE_TOLERANCE]
        if len(kept) < len(p):
            p, changed = kept, True
            continue
        n = len(p)
        lengths = [math.dist(p[i], p[(i + 1) % n]) for i in range(n)]
        for i in sorted(range(n), key=lengths.__getitem__):
            j = (i + 1) % n
            if lengths[i] >= short or n <= 4:
                break
            dx, dy = abs(p[j][0] - p[i][0]), abs(p[j][1] - p[i][1])
            if math.degrees(math.atan2(min(dx, dy), max(dx, dy))) < SIDE_TOLERANCE:
                continue  # along x or y: a true side, however short
            corner = _line_intersection(p[i - 1], p[i], p[j], p[(j + 1) % n])
            if corner is None or max(math.dist(corner, p[i]), math.dist(corner, p[j])) > short:
                continue  # a step between parallel sides, not a cut corner
            del p[j]
            p[i if j > i else i - 1] = corner
            changed = True
            break
    return np.array(p, float).reshape(-1, 2)


def _line_intersection(a0, a1, b0, b1) -> tuple[float, float] | None:
    """Where the line through a0, a1 meets the line through b0, b1 (None if they are parallel)."""
    dax, day, dbx, dby = a1[0] - a0[0], a1[1] - a0[1], b1[0] - b0[0], b1[1] - b0[1]
    denominator = dax * dby - day * dbx
    if abs(denominator) < 1e-12 * (math.hypot(dax, day) * math.hypot(dbx, dby) + 1e-30):
        return None
    t = ((b0[0] - a0[0]) * dby - (b0[1] - a0[1]) * dbx) / denominator
    return a0[0] + t * dax, a0[1] + t * day
