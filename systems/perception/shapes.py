"""Shape classes (Algorithm 1, step 7): which footprint is a tool, the tube, the cube, the reach task's wall or its
zone, and each one's frame and boxes in it (docs/conventions.md). A shape that is none of these is `unknown`, with
its footprint.

Shape decides the class, never colour:
- a tool is a long rectilinear shape: a handle (the footprint's length, nearly all of its columns) and hooks, any
  number on either side, sticking out of it sideways (a stick is a thin convex rectangle; an L, T, J, F or rake the
  non-convex ones), its corners those of its handle and hooks;
- the tube is a region of the tube's size that nearly fills its rectangle, with its floor seen as a hole; its
  mouth is the end where the floor reaches the rectangle's end (a wall closes the other);
- the cube is a square face of about the cube's size;
- the wall is a rectangular top face of the wall's length and width, at the wall's height (a taller neighbour, the
  cube beside it, may hide a strip of it);
- the zone is a flat rectangle of the zone's size drawn on the table.
What the classes need of the scene (heights, sizes, the table, which of these it holds) is background knowledge:
`Knowledge`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from systems.messages import Box2, DetectedObject, Hook, Pose2, box_corners, wrap_angle
from systems.perception.footprints import (
    POLYGON_TOLERANCE,
    Footprint,
    ShapeFeatures,
    measure_spans,
    polygon_features,
    square,
)


@dataclass(frozen=True)
class Knowledge:
    """Background knowledge about the scene: the heights of the planes objects are bounded by, the sizes of the
    cube, the tube and the tools as far as classification needs them, and the table, on which every object lies."""

    table_z: float
    tube_floor_z: float  # top of the tube's floor plate: the free space, and the cube's base inside the tube
    tube_top_z: float  # top of the tube's walls
    cube_size: float
    tool_thickness: float
    tube_size: tuple[float, float] | None = None  # the tube's outer length (along its axis) and width; None: any
    table: tuple[float, float, float, float] | None = None  # the table top (x_min, y_min, x_max, y_max) in W
    # The objects the scene holds besides the tools (and unknown shapes): perception looks for these, and trusts a
    # first look only if it finds them all. The tube task's, or the reach task's ("zone", "wall", "cube").
    kinds: tuple[str, ...] = ("tube", "cube")
    wall_size: tuple[float, float, float] | None = None  # the wall block's length, width and height
    zone_size: tuple[float, float, float] | None = None  # the zone's length, width and its drawing's height


# What a tool, a tube and a cube can look like, in metres (background knowledge, loose on purpose).
TOOL_HANDLE_WIDTH = (0.005, 0.08)
TOOL_LENGTH = (0.10, 0.60)
TOOL_ASPECT = 4.0  # a handle is at least this many times as long as it is wide
TOOL_MAX_HOOK_LENGTH = 0.16
ALONG_Y = 1e-9  # radians: a tool this near W's y lies along it (yaw pi/2), not against it (-pi/2)
# Hooks whose area-weighted mean position along the handle is further than this part of the handle's length from
# its centre name the tool's back end (docs/conventions.md, "Tool frame"). A tenth, 3 cm of a 0.30 m handle, is
# well above perception's error: it places a hook's centre within 2 mm and its sides within 3 mm
# (tests/systems/test_perception_accuracy.py), which moves the mean by a few millimetres. The tool sets' hooks at
# an end are 0.14 m from the centre, the unseen rake's mean 0.08 m, a middle hook's 0.
END_BALANCE = 0.1
TOOL_MISMATCH = 0.03  # the part of a tool's area its footprint may differ from its handle and hooks by...
EDGE_BAND = 0.002  # ...further than this from their outline
MIN_HOOK_LENGTH = 0.008  # a hook sticks out of the handle at least this far
PLAIN_COLUMNS = 16  # the handle's sides are measured across this many of the columns that are just the handle
TUBE_MIN_AREA = 0.01
TUBE_SIZE_TOLERANCE = 0.01
CUBE_SIZE_RATIO = (0.6, 1.4)
CUBE_FILL = 0.85  # a cube's face fills this much of its minimum-area rectangle, at least (a square: all of it)
CUBE_MAX_VERTICES = 6
WALL_CONTACT = 0.002  # a cube's side this close to where a wall hides the cube is against that wall
WALL_LINES = np.array([0.002, 0.004, 0.006])  # the tube's ends are measured along its walls, this far inside
FACE_LINES = 5
FLOOR_LINES = 7
UNKNOWN_AREA = (4e-4, 0.25)  # what is smaller is noise, what is larger no object on the table


@dataclass(frozen=True)
class Detection:
    """One object found in one image, before it has an id: its kind, its frame O (`pose`, X_WO) and boxes in it,
    as in the record (DetectedObject), and the shape features of its polygon."""

    kind: str
    pose: Pose2
    extent: Box2
    handle: Box2 | None = None
    hooks: tuple[Hook, ...] = ()
    free_space: Box2 | None = None
    outline: tuple[tuple[float, float], ...] = ()
    features: ShapeFeatures | None = None

    def to_object(self, object_id: str) -> DetectedObject:
        return DetectedObject(self.kind, object_id, self.pose, self.extent, handle=self.handle, hooks=self.hooks,
                              free_space=self.free_space, outline=self.outline)

    def corners(self) -> np.ndarray:
        return self.pose.apply(box_corners(self.extent))


def rebox(box: Box2, X_AB: Pose2) -> Box2:
    """A box of frame A in frame B, where B is A turned by a multiple of a quarter turn (X_AB): the box around its
    corners."""
    return corners_box(box, X_AB.inverse())


def corners_box(box: Box2, X_BA: Pose2) -> Box2:
    """The box in frame B around the corners of a box of frame A, A being X_BA in B (four points: plain Python is
    quicker than numpy here)."""
    c, s = math.cos(X_BA.yaw), math.sin(X_BA.yaw)
    corners = ((box.x_min, box.y_min), (box.x_max, box.y_min), (box.x_max, box.y_max), (box.x_min, box.y_max))
    xs, ys = [x * c - y * s + X_BA.x for x, y in corners], [x * s + y * c + X_BA.y for x, y in corners]
    return Box2(min(xs), min(ys), max(xs), max(ys))


# ----------------------------------------------------------------------------------------------------------------
# Tools.

@dataclass(frozen=True)
class ToolParts:
    """A tool's handle and its hooks' boxes and sides, in the footprint's frame (x along the handle)."""

    handle: Box2
    hooks: tuple[tuple[Box2, str], ...]


@dataclass(frozen=True)
class _ToolRaster:
    """What the raster says of a tool (`split_tools`): its handle's box and its hooks (side, handle's side, tip, x_min,
    x_max), and the lines to measure them exactly along: x = across_x (the handle's `plain` columns first, then
    three across each hook) around y_mid, and y = along_y around around_x (three along the handle's centre line,
    then one halfway out along each hook)."""

    handle: tuple[float, float, float, float]
    hooks: list[tuple[str, float, float, float, float]]
    plain: int
    across_x: list[float]
    y_mid: float
    along_y: list[float]
    around_x: list[float]


def split_tools(footprints: list[Footprint]) -> list[ToolParts | None]:
    """Tools' footprints (x along their lengths), each split into the handle and the hooks sticking out of it
    sideways.

    The handle spans the tool's whole length; in most columns the footprint is just the handle, so the handle's
    sides are the median of the columns' lowest and highest cells. A hook is a run of columns reaching at least
    MIN_HOOK_LENGTH beyond a side; its extent along x is measured halfway out, clear of the corner where it
    meets the handle. The raster finds the parts; their sides are then measured on the footprint's polygons
    (`measure_spans`, for all the footprints at once), exactly, where the raster says they are clear of corners:
    the handle's sides across its plain columns, its ends along its centre line, a hook's tip across its middle
    columns and its sides halfway out."""
    rasters = [_tool_raster(footprint) for footprint in footprints]
    measured = iter(measure_spans([(footprint, raster.across_x, raster.y_mid, raster.along_y, raster.around_x)
                                   for footprint, raster in zip(footprints, rasters, strict=True) if raster]))
    return [_measured_tool(raster, next(measured)) if raster else None for raster in rasters]


def _tool_raster(footprint: Footprint) -> _ToolRaster | None:
    mask = footprint.mask
    first, _, count, _ = cv2.boundingRect(mask.view(np.uint8))
    if count < 2:
        return None
    last = first + count - 1
    if cv2.countNonZero(cv2.reduce(mask[:, first:last + 1].view(np.uint8), 0, cv2.REDUCE_MAX)) < count:
        return None  # a gap across: no handle holds it together
    by_column = np.ascontiguousarray(mask[:, first:last + 1].T)  # a row per column, for speed
    low = by_column.argmax(axis=1)
    high = mask.shape[0] - 1 - by_column[:, ::-1].argmax(axis=1)
    middle = len(low) // 2
    handle_low, handle_high = int(np.partition(low, middle)[middle]), int(np.partition(high, middle)[middle])
    if handle_high <= handle_low:
        return None
    cell, x0, y0 = footprint.cell, footprint.x0, footprint.y0
    reach = int(round(MIN_HOOK_LENGTH / cell))
    hooks = []
    for side, beyond in (("left", high > handle_high + reach), ("right", low < handle_low - reach)):
        for start, stop in _runs(beyond):
            edge, tip = (handle_high + 1, int(high[start:stop].max()) + 1) if side == "left" else \
                (handle_low, int(low[start:stop].min()))
            # The hook's columns halfway out, within its run widened by the handle's corner allowance.
            window = slice(max(first + start - reach, 0), min(first + stop + reach, mask.shape[1]))
            across = np.flatnonzero(mask[(edge + tip) // 2, window])
            if len(across) >= 2 and abs(tip - edge) >= 2:
                hooks.append((side, y0 + edge * cell, y0 + tip * cell, x0 + (window.start + int(across[0])) * cell,
                              x0 + (window.start + int(across[-1]) + 1) * cell))
    plain = np.flatnonzero((np.abs(low - handle_low) <= 1) & (np.abs(high - handle_high) <= 1)).tolist()
    n = min(len(plain), PLAIN_COLUMNS)  # of them, evenly spread, the first and the last among them
    spread = [int(k) for k in _evenly(0, len(plain) - 1, n)] if n > 1 else [0] * n
    across_x = [x0 + (first + plain[k] + 0.5) * cell for k in spread]
    for _, _, _, x_min, x_max in hooks:
        across_x += _evenly(x_min + 0.25 * (x_max - x_min), x_max - 0.25 * (x_max - x_min), 3)
    y_mid, x_mid = y0 + (handle_low + handle_high + 1) / 2 * cell, x0 + (first + last + 1) / 2 * cell
    quarter = (y0 + (handle_high + 1) * cell - (y0 + handle_low * cell)) / 4
    return _ToolRaster((x0 + first * cell, y0 + handle_low * cell, x0 + (last + 1) * cell,
                        y0 + (handle_high + 1) * cell), hooks, n, across_x, y_mid,
                       [y_mid - quarter, y_mid, y_mid + quarter, *((y_edge + y_tip) / 2 for _, y_edge, y_tip, _, _
                                                                  in hooks)],
                       [x_mid] * 3 + [(x_min + x_max) / 2 for *_, x_min, x_max in hooks])


def _measured_tool(raster: _ToolRaster, spans: tuple[np.ndarray, ...]) -> ToolParts | None:
    low_y, high_y, low_x, high_x = (values.tolist() for values in spans)
    n, (raster_x_min, raster_y_min, raster_x_max, raster_y_max) = raster.plain, raster.handle
    y_min, y_max = _median(low_y[:n], raster_y_min), _median(high_y[:n], raster_y_max)
    x_min, x_max = _median(low_x[:3], raster_x_min), _median(high_x[:3], raster_x_max)
    if not (x_min < x_max and y_min < y_max):
        return None  # the measurements contradict the raster: no shape of a handle
    hooks = []
    for k, (side, _, y_tip, hook_x_min, hook_x_max) in enumerate(raster.hooks):
        tips = slice(n + 3 * k, n + 3 * k + 3)
        hook_y_min, hook_y_max = (y_max, _median(high_y[tips], y_tip)) if side == "left" else \
            (_median(low_y[tips], y_tip), y_min)
        hook_x_min, hook_x_max = _median(low_x[k + 3:k + 4], hook_x_min), _median(high_x[k + 3:k + 4], hook_x_max)
        if not (hook_x_min < hook_x_max and hook_y_min < hook_y_max):
            return None
        hooks.append((Box2(hook_x_min, hook_y_min, hook_x_max, hook_y_max), side))
    return ToolParts(Box2(x_min, y_min, x_max, y_max), tuple(hooks))


def _box_or(raster: Box2, x_min: float, y_min: float, x_max: float, y_max: float) -> Box2:
    """The box of the measured sides, or the raster's where they contradict one another."""
    return Box2(x_min, y_min, x_max, y_max) if x_min < x_max and y_min < y_max else raster


def _median(values, otherwise: float) -> float:
    """The median of the values (a list or an array, of numbers and NaN) that are numbers (the upper of the middle
    two of an even number; the raster's estimate `otherwise` if none is)."""
    values = [v for v in (values.tolist() if isinstance(values, np.ndarray) else values) if v == v]  # not NaN
    values.sort()
    return values[len(values) // 2] if values else float(otherwise)


def _evenly(low: float, high: float, count: int) -> list[float]:
    """`count` values evenly spaced from low to high, both included (as np.linspace, for a few, at less cost)."""
    step = (high - low) / (count - 1)
    return [k * step + low for k in range(count - 1)] + [high]


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) of every run of True."""
    changes = (np.flatnonzero(flags[1:] != flags[:-1]) + 1).tolist()
    bounds = [0] * bool(flags[0]) + changes + [len(flags)] * bool(flags[-1])
    return list(zip(bounds[::2], bounds[1::2], strict=True))


def hooked_end(handle: Box2, hooks) -> int:
    """Which end of a handle its hooks (their boxes, in the handle's frame) name as the tool's back end
    (docs/conventions.md, "Tool frame"): +1 the +x end, -1 the -x end, where the hooks' area-weighted mean position
    along the handle is further than END_BALANCE of the handle's length from its centre; 0 for neither (no hooks,
    or hooks balanced about the centre: a stick, a middle hook, a symmetric rake)."""
    areas = [box.width_x * box.width_y for box in hooks]
    if not areas:
        return 0
    mean = sum(area * box.center[0] for area, box in zip(areas, hooks, strict=True)) / sum(areas)
    offset = mean - handle.center[0]
    return 0 if abs(offset) <= END_BALANCE * handle.width_x else 1 if offset > 0 else -1


def hook_end(handle: Box2, x: float) -> str:
    """Which end of the handle a hook centred at x is at: the back (+x) third, the front third, or the middle."""
    u = (x - handle.x_min) / handle.width_x
    return "back" if u > 2 / 3 else "front" if u < 1 / 3 else "middle"


def expected_vertices(parts: ToolParts) -> int:
    """The corners of a handle with these hooks: four, and per hook two where it is flush with an end of the
    handle (the hook's outer side continues the handle's end), else four."""
    corners = 4
    tolerance = 2 * POLYGON_TOLERANCE
    for box, _ in parts.hooks:
        flush = abs(box.x_max - parts.handle.x_max) < tolerance or abs(box.x_min - parts.handle.x_min) < tolerance
        corners += 2 if flush else 4
    return corners


def classify_tools(footprints: list[Footprint]) -> list[tuple[ToolParts, ShapeFeatures] | None]:
    """Which footprints are tools (`classify_tool`), all split at once (`split_tools`)."""
    return [None if parts is None else classify_tool(footprint, parts)
            for footprint, parts in zip(footprints, split_tools(footprints), strict=True)]


def classify_tool(footprint: Footprint, parts: ToolParts) -> tuple[ToolParts, ShapeFeatures] | None:
    """A tool is a long rectilinear shape made of a handle and hooks: the footprint, split into them (`parts`),
    is their union to within TOOL_MISMATCH of its area, beyond the edge's wavering (what is left over is the slivers
    the two projections leave at inner corners). The polygon of that union is the tool's: a stick a convex
    rectangle, a tool with hooks a non-convex polygon with the corners of its handle and hooks."""
    handle = parts.handle
    if not (TOOL_HANDLE_WIDTH[0] <= handle.width_y <= TOOL_HANDLE_WIDTH[1]
            and TOOL_LENGTH[0] <= handle.width_x <= TOOL_LENGTH[1] and handle.width_x >= TOOL_ASPECT * handle.width_y):
        return None
    if any(box.width_y > TOOL_MAX_HOOK_LENGTH for box, _ in parts.hooks):
        return None
    area = handle.width_x * handle.width_y + sum(box.width_x * box.width_y for box, _ in parts.hooks)
    if _unexplained(footprint, [handle, *(box for box, _ in parts.hooks)]) > TOOL_MISMATCH * area:
        return None
    perimeter = 2 * (handle.width_x + handle.width_y) + sum(2 * box.width_y for box, _ in parts.hooks)
    vertices = expected_vertices(parts)
    # A simple rectilinear polygon turns four times more one way than the other: at its convex and reflex corners.
    angles = (90.0,) * ((vertices + 4) // 2) + (270.0,) * ((vertices - 4) // 2)
    extent = box_around([handle, *(box for box, _ in parts.hooks)])
    return parts, ShapeFeatures(vertices, area, perimeter, angles, not parts.hooks, extent.width_x, extent.width_y)


def box_around(boxes: list[Box2]) -> Box2:
    """The box around boxes."""
    return Box2(min([b.x_min for b in boxes]), min([b.y_min for b in boxes]), max([b.x_max for b in boxes]),
                max([b.y_max for b in boxes]))


def _unexplained(footprint: Footprint, boxes: list[Box2]) -> float:
    """The area (m^2) by which a footprint and the union of boxes (in its frame) differ, more than EDGE_BAND from
    the union's boundary (where the edge's place wavers by a pixel)."""
    x0, y0, cell = footprint.x0, footprint.y0, footprint.cell
    union = np.zeros(footprint.mask.shape, np.uint8)
    for box in boxes:
        union[round((box.y_min - y0) / cell):round((box.y_max - y0) / cell),
              round((box.x_min - x0) / cell):round((box.x_max - x0) / cell)] = 1
    band = square(2 * int(round(EDGE_BAND / footprint.cell)) + 1)
    mask = footprint.mask.view(np.uint8)
    outside = cv2.countNonZero(cv2.subtract(mask, cv2.dilate(union, band)))
    missing = cv2.countNonZero(cv2.subtract(cv2.erode(union, band, borderValue=0), mask))
    return (outside + missing) * footprint.cell ** 2


def hook_order(hooks) -> tuple[Hook, ...]:
    """A tool's hooks in the order the translator numbers them (<tool>_hook_<N>): from the back end to the front,
    and at one place along the handle (their spans overlap), left before right. The order must not depend on a
    millimetre of measurement: the hooks of a T at the back, sorted by their ends alone, swapped from one look to
    the next, and a plan made for the right one moved the left one."""
    ordered = sorted(hooks, key=lambda h: -h.box.center[0])
    places: list[list[Hook]] = []
    for hook in ordered:
        if places and hook.box.x_max > min(h.box.x_min for h in places[-1]):
            places[-1].append(hook)
        else:
            places.append([hook])
    return tuple(h for place in places for h in sorted(place, key=lambda h: h.side))


def tool_detection(parts: ToolParts, frame: Pose2, features: ShapeFeatures | None = None) -> Detection:
    """The tool whose parts are `parts` in the frame `frame`: its frame T at the handle's centre, +x to its back
    end, the end its hooks name (`hooked_end`), or where they name none, the end away from the robot (yaw in
    (-pi/2, pi/2]; the record then keeps the end of the tool's last estimate, record.facing)."""
    x, y = parts.handle.center
    end = hooked_end(parts.handle, [box for box, _ in parts.hooks])
    turn = end < 0 if end else not -math.pi / 2 + ALONG_Y < wrap_angle(frame.yaw) <= math.pi / 2 + ALONG_Y

    def in_T(box: Box2) -> Box2:
        if turn:
            return Box2(x - box.x_max, y - box.y_max, x - box.x_min, y - box.y_min)
        return Box2(box.x_min - x, box.y_min - y, box.x_max - x, box.y_max - y)

    handle = in_T(parts.handle)
    hooks = []
    for box, side in parts.hooks:
        box_T = in_T(box)
        hooks.append(Hook(box_T, hook_end(handle, box_T.center[0]),
                          side if not turn else ("right" if side == "left" else "left")))
    hooks = hook_order(hooks)
    extent = box_around([handle, *(h.box for h in hooks)])
    return Detection("tool", frame.compose(Pose2(x, y, math.pi if turn else 0.0)), extent, handle=handle,
                     hooks=tuple(hooks), features=features)


# ----------------------------------------------------------------------------------------------------------------
# The cube and the tube.

def classify_cube(footprint: Footprint, knowledge: Knowledge) -> ShapeFeatures | None:
    """A cube's top face: a convex square of about the cube's size. The top face of a small cube is a few dozen
    pixels across, so a pixel's step along a side (where a sliver of a side face shows) is a large part of it:
    convexity is measured as solidity, the corners are those of the hull simplified to a tenth of a side, and
    squareness by the polygon's minimum-area rectangle, which it must nearly fill, rather than by its corners' count
    and angles: a tube's wall that the camera looks over hides a strip of the face, and where that strip ends the
    simplified polygon may keep a fifth or sixth corner, or turn a few degrees from the frame."""
    largest = footprint.largest_outline()
    if largest is None:
        return None
    hull = cv2.convexHull(largest)
    solidity = cv2.contourArea(largest) / max(cv2.contourArea(hull), 1e-9)
    outline = footprint.polygon(hull, 0.1 * knowledge.cube_size)
    if len(outline) < 4:
        return None
    features = polygon_features(outline)
    _, (side_a, side_b), _ = cv2.minAreaRect(outline.astype(np.float32))
    low, high = (r * knowledge.cube_size for r in CUBE_SIZE_RATIO)
    if (features.vertices <= CUBE_MAX_VERTICES and features.convex and solidity > 0.9
            and features.area >= CUBE_FILL * side_a * side_b and max(side_a, side_b) < 1.3 * min(side_a, side_b)
            and low <= min(side_a, side_b) and max(side_a, side_b) <= high
            and low ** 2 <= features.area <= high ** 2 and 4 * low <= features.perimeter <= 4 * high):
        return features
    return None


def face_box(footprint: Footprint) -> Box2:
    """A square face's rectangle in its footprint's frame, its sides measured on the footprint's polygons across
    the middle half of the face each way (the median of FACE_LINES lines: a sliver of a side face along part of a
    side does not count)."""
    box = footprint.box()
    across_x = _evenly(box.x_min + 0.25 * box.width_x, box.x_max - 0.25 * box.width_x, FACE_LINES)
    across_y = _evenly(box.y_min + 0.25 * box.width_y, box.y_max - 0.25 * box.width_y, FACE_LINES)
    low_y, high_y, low_x, high_x = footprint.spans(across_x, box.center[1], across_y, box.center[0])
    return _box_or(box, _median(low_x, box.x_min), _median(low_y, box.y_min), _median(high_x, box.x_max),
                   _median(high_y, box.y_max))


def cube_detection(box: Box2, frame: Pose2, features: ShapeFeatures | None = None) -> Detection:
    """The cube whose top face is `box` in the frame `frame`: its frame at the face's centre, turned by the
    quarter turn that puts its yaw in [-pi/4, pi/4)."""
    x, y = box.center
    turns = math.floor((wrap_angle(frame.yaw) + math.pi / 4) / (math.pi / 2))
    X_FO = Pose2(x, y, -turns * math.pi / 2)
    centred = Box2(box.x_min - x, box.y_min - y, box.x_max - x, box.y_max - y)
    return Detection("cube", frame.compose(X_FO), rebox(centred, Pose2(0.0, 0.0, X_FO.yaw)), features=features)


def classify_tube(footprint: Footprint, knowledge: Knowledge) -> ShapeFeatures | None:
    """A tube's silhouette: a region that nearly fills its rectangle (its mouth is lower than its walls, so the
    footprint has a shallow notch there) and is the tube's size, with the floor as a hole (checked by the caller).
    A tool in the tube, or the arm above it, joins its silhouette: then it is no tube. Its polygon is that
    rectangle."""
    box, area = footprint.box(), footprint.area
    if box is None or area < TUBE_MIN_AREA or area < 0.9 * box.width_x * box.width_y:
        return None
    if knowledge.tube_size is not None and max(abs(box.width_x - knowledge.tube_size[0]),
                                               abs(box.width_y - knowledge.tube_size[1])) > TUBE_SIZE_TOLERANCE:
        return None
    return ShapeFeatures(4, area, 2 * (box.width_x + box.width_y), (90.0,) * 4, True, box.width_x, box.width_y)


def tube_box(footprint: Footprint) -> Box2:
    """The tube's outer rectangle in its footprint's frame (x along its axis), its sides measured on the
    footprint's polygons: across the middle of its length, and its ends along its walls, just inside their outer
    faces (the mouth's floor, lower than the walls, leaves a notch in between)."""
    box = footprint.box()
    x_mid, y_mid = box.center
    walls = np.concatenate([box.y_min + WALL_LINES, box.y_max - WALL_LINES])
    low_y, high_y, low, high = footprint.spans(
        _evenly(box.x_min + 0.2 * box.width_x, box.x_max - 0.2 * box.width_x, 9), y_mid, walls, x_mid)
    whole = high - low > 0.9 * box.width_x  # a line that a dent in the outline cuts short says nothing of the ends
    return _box_or(box, _median(low[whole], box.x_min), _median(low_y, box.y_min),
                   _median(high[whole], box.x_max), _median(high_y, box.y_max))


def floor_box(footprint: Footprint) -> Box2:
    """The rectangle of the tube's floor seen between its walls (a hole's footprint, in the tube's frame): its
    sides measured on the footprint's polygons along lines across its middle, the farthest each way (the cube,
    on the floor against a wall, cuts the lines that cross it short)."""
    box = footprint.box()
    across_x = _evenly(box.x_min + 0.15 * box.width_x, box.x_max - 0.15 * box.width_x, FLOOR_LINES)
    across_y = _evenly(box.y_min + 0.15 * box.width_y, box.y_max - 0.15 * box.width_y, FLOOR_LINES)
    low_y, high_y, low_x, high_x = footprint.spans(across_x, box.center[1], across_y, box.center[0])

    def farthest(values, pick, otherwise):
        values = [v for v in values.tolist() if math.isfinite(v)]
        return pick(values) if values else otherwise

    return _box_or(box, farthest(low_x, min, box.x_min), farthest(low_y, min, box.y_min),
                   farthest(high_x, max, box.x_max), farthest(high_y, max, box.y_max))


def tube_detection(outer: Box2, inner: Box2, frame: Pose2, features: ShapeFeatures | None = None
                   ) -> Detection | None:
    """The tube whose outer footprint is `outer` and whose floor seen between its walls is `inner`, both in the
    frame `frame` (x along its axis): its mouth is the end where the floor reaches the footprint's end, the other
    is closed by the back wall. Its frame is at the middle of the mouth, +x into the tube; the free space starts
    at the mouth."""
    mouth_at_low = inner.x_min - outer.x_min < outer.x_max - inner.x_max
    X_FT = Pose2(outer.x_min if mouth_at_low else outer.x_max, outer.center[1], 0.0 if mouth_at_low else math.pi)
    extent, free = rebox(outer, X_FT), rebox(inner, X_FT)
    if free.x_max <= 0.0:
        return None  # no floor behind the mouth: no tube
    return Detection("tube", frame.compose(X_FT), Box2(0.0, extent.y_min, extent.x_max, extent.y_max),
                     free_space=Box2(0.0, free.y_min, free.x_max, free.y_max), features=features)


def cube_behind_walls(cube: Box2, X_WF: Pose2, tube: Detection, camera_position: np.ndarray,
                      knowledge: Knowledge) -> Box2:
    """The cube's top face `cube` (a box in the frame X_WF, whose axes are the tube's, give or take a few degrees)
    with each side the tube's walls hide from the camera moved out to the wall.

    A wall higher than the cube hides a strip of the cube's top next to it when the camera looks over that wall:
    the strip between the wall and where the line of sight over the wall's inner top edge meets the plane of the
    cube's top. A side of the cube that ends at that line (within a pixel or two) is against the wall. All of
    this is in the tube's frame, where the walls run along its axes."""
    top = knowledge.tube_floor_z + knowledge.cube_size
    if top >= knowledge.tube_top_z:
        return cube
    X_TW = tube.pose.inverse()
    c = X_TW.apply(np.asarray(camera_position, float)[:2]).tolist()
    scale = (top - camera_position[2]) / (knowledge.tube_top_z - camera_position[2])

    def sight(x: float, y: float) -> tuple[float, float]:
        """Where the line of sight over the wall's edge at (x, y) of the tube's frame meets the cube's top."""
        return c[0] + (x - c[0]) * scale, c[1] + (y - c[1]) * scale

    seen = corners_box(cube, X_TW.compose(X_WF))
    inner = tube.free_space
    x_mid, y_mid = seen.center
    moves = [0.0, 0.0, 0.0, 0.0]  # how far each side of `seen` goes out: x_min, y_min, x_max, y_max
    line = sight(x_mid, inner.y_min)[1]
    if line > inner.y_min and seen.y_min < line + WALL_CONTACT:
        moves[1] = inner.y_min - seen.y_min
    line = sight(x_mid, inner.y_max)[1]
    if line < inner.y_max and seen.y_max > line - WALL_CONTACT:
        moves[3] = inner.y_max - seen.y_max
    line = sight(inner.x_max, y_mid)[0]
    if line < inner.x_max and seen.x_max > line - WALL_CONTACT:
        moves[2] = inner.x_max - seen.x_max
    # The same moves in the cube's frame, whose axes are the tube's turned by a few degrees.
    return Box2(cube.x_min + moves[0], cube.y_min + moves[1], cube.x_max + moves[2], cube.y_max + moves[3])


# ----------------------------------------------------------------------------------------------------------------
# The reach task's wall and zone.

WALL_HIDDEN = 0.015  # a taller neighbour (the cube) may hide a strip of the wall's top face this wide, at most
BLOCK_CONTACT = 0.004  # a cube's side this close to the wall block's inner face is against it
WALL_SIZE_TOLERANCE = 0.006  # a wall's face, or a zone, may measure this much larger than it is
ZONE_SIZE_TOLERANCE = 0.01  # ...and a zone this much smaller or larger
RECTANGLE_FILL = 0.85  # a rectangle's footprint fills its box this much at least (its raster's edge cells count half)


def wall_sized(length: float, width: float, knowledge: Knowledge) -> bool:
    """Whether a face this long and wide (m, on the plane of the wall's top) may be the wall's: as large as the
    wall's top, or smaller by a strip a taller neighbour hides."""
    wall_length, wall_width, _ = knowledge.wall_size
    return (wall_length - WALL_HIDDEN <= length <= wall_length + WALL_SIZE_TOLERANCE
            and wall_width - WALL_HIDDEN <= width <= wall_width + WALL_SIZE_TOLERANCE)


def classify_rectangle(footprint: Footprint, length: float, width: float, low: float, high: float) -> \
        ShapeFeatures | None:
    """A rectangle of about length x width (its sides within `low` below and `high` above them, its longer side
    along the footprint's x): its box nearly filled, the features of its box."""
    box, area = footprint.box(), footprint.area
    if box is None or area < RECTANGLE_FILL * box.width_x * box.width_y:
        return None
    long_side, short_side = max(length, width), min(length, width)
    if not (long_side - low <= box.width_x <= long_side + high
            and short_side - low <= box.width_y <= short_side + high):
        return None
    return ShapeFeatures(4, area, 2 * (box.width_x + box.width_y), (90.0,) * 4, True, box.width_x, box.width_y)


def wall_box(face: Box2, frame: Pose2, camera_position: np.ndarray, knowledge: Knowledge) -> Box2:
    """The wall's top face from the part of it seen (`face`, a box in `frame`, x along its longer side): a side
    that measures short of the wall's size is hidden in part by a taller neighbour, the cube beside it. Only a side
    that faces the point below the camera can be hidden (a line of sight to the face passes over what lies between
    it and that point), so that side goes out to the wall's size; the other is where it is seen."""
    wall_length, wall_width, _ = knowledge.wall_size
    c_x, c_y = frame.inverse().apply(np.asarray(camera_position, float)[:2]).tolist()
    x_min, y_min, x_max, y_max = face.corners()
    sizes = (max(wall_length, wall_width), min(wall_length, wall_width))
    if x_max - x_min < sizes[0]:
        if c_x < x_min:
            x_min = x_max - sizes[0]
        elif c_x > x_max:
            x_max = x_min + sizes[0]
    if y_max - y_min < sizes[1]:
        if c_y < y_min:
            y_min = y_max - sizes[1]
        elif c_y > y_max:
            y_max = y_min + sizes[1]
    return Box2(x_min, y_min, x_max, y_max)


def cube_against_wall(cube: Box2, X_WF: Pose2, wall: Detection, knowledge: Knowledge) -> Box2:
    """The cube's top face `cube` (a box in the frame X_WF, whose axes are the wall's), where its side towards the
    wall ends within BLOCK_CONTACT of the wall's inner face: it stands against the wall, that side at the wall's
    inner face (known from the wall's outer side and its width, `wall_box`) and the other, on its open side, the
    cube's size from it. Where the camera looks over the cube at the wall, the edge between their tops, with no
    shaded side between them, is the weakest of the face's; on the open side a side face a pixel or two wide joins
    its two edges into one band, which takes a pixel or two off the face."""
    X_FW = X_WF.inverse().compose(wall.pose)
    _, y_min, _, y_max = corners_box(wall.extent, X_FW).corners()
    x_min, c_min, x_max, c_max = cube.corners()
    if X_FW.y > 0 and abs(c_max - y_min) < BLOCK_CONTACT:
        return Box2(x_min, y_min - knowledge.cube_size, x_max, y_min)
    if X_FW.y < 0 and abs(c_min - y_max) < BLOCK_CONTACT:
        return Box2(x_min, y_max, x_max, y_max + knowledge.cube_size)
    return cube


def rectangle_detection(kind: str, box: Box2, frame: Pose2, length: float, width: float,
                        features: ShapeFeatures | None = None) -> Detection:
    """The wall or the zone whose rectangle is `box` in the frame `frame` (x along its longer side): its frame at
    the rectangle's centre, +x along its `length` (the wall's along the zone's direction, the zone's towards the
    cube), the way away from the robot (yaw in (-pi/2, pi/2]; docs/conventions.md)."""
    x, y = box.center
    turn = 0.0 if length >= width else math.pi / 2
    yaw = wrap_angle(frame.yaw + turn)
    if not -math.pi / 2 + ALONG_Y < yaw <= math.pi / 2 + ALONG_Y:
        turn += math.pi
    X_FO = Pose2(x, y, turn)
    centred = Box2(box.x_min - x, box.y_min - y, box.x_max - x, box.y_max - y)
    return Detection(kind, frame.compose(X_FO), rebox(centred, Pose2(0.0, 0.0, turn)), features=features)


# ----------------------------------------------------------------------------------------------------------------
# Unknown shapes.

def unknown_detection(footprint: Footprint, knowledge: Knowledge) -> Detection | None:
    """A shape that is no tool, tube or cube, lying on the table: its frame at the centre of its footprint's
    minimum-area rectangle (x along the rectangle's longer side), that rectangle as its extent, and its
    footprint's polygon in W. None for what is too small or too large to be an object, or not on the table."""
    polygon = footprint.outline(square=False)
    if len(polygon) < 3 or not UNKNOWN_AREA[0] <= footprint.area <= UNKNOWN_AREA[1]:
        return None
    outline_W = footprint.frame.apply(polygon)
    if knowledge.table is not None:
        x0, y0, x1, y1 = knowledge.table
        if (outline_W[:, 0].min() < x0 or outline_W[:, 0].max() > x1 or outline_W[:, 1].min() < y0
                or outline_W[:, 1].max() > y1):
            return None
    (cx, cy), (w, h), angle = cv2.minAreaRect(polygon.astype(np.float32))
    if min(w, h) <= 0:
        return None
    yaw = math.radians(angle) if w >= h else math.radians(angle) + math.pi / 2
    length, width = max(w, h), min(w, h)
    pose = footprint.frame.compose(Pose2(float(cx), float(cy), wrap_angle(yaw)))
    return Detection("unknown", pose, Box2(-length / 2, -width / 2, length / 2, width / 2),
                     outline=tuple((float(x), float(y)) for x, y in outline_W), features=polygon_features(polygon))
