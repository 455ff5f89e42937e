"""The paper's Fig. 4: a camera image marked with the objects perception reported in it. Each object gets a dot
at each corner of its box (the min corner and the max corner larger) and a label with its id and class; a tool's
label lists its hooks, numbered as the translator names them (<tool>_hook_<N>, N in record order). The chosen
tool, when given, is framed, its chosen hook outlined and the point where the hand takes it marked, each with a
label of its own. Labels never overlap one another, stay inside the image, keep off the objects where they can,
and a line joins each to the point it names (`label_layout`)."""

import dataclasses as dc
from pathlib import Path

import cv2
import numpy as np

from diagrams.scenario import Scenario
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.messages import Box2, DetectedObject, box_corners, grasp_of
from systems.perception.camera import CameraModel, plane_to_pixels
from systems.perception.shapes import Knowledge
from systems.tool_geometry import grasp_point, in_grasp

# RGB colours of the marks.
MIN_CORNER, MAX_CORNER, OTHER_CORNER = (255, 230, 0), (0, 230, 255), (255, 255, 255)
PART_CORNER, FREE_SPACE_CORNER, CHOSEN_FRAME = (255, 0, 255), (0, 200, 0), (255, 60, 60)
LABEL_BACKGROUND, CHOSEN_BACKGROUND = (20, 20, 20), (150, 20, 20)
FONT, FONT_SCALE, LINE_HEIGHT, PADDING = cv2.FONT_HERSHEY_SIMPLEX, 0.45, 15, 3
ANCHOR_CLEARANCE = 5  # pixels a label keeps from every point a label names
GRID = 4  # pixels between two candidate places of a label
COVER_COST = 0.05  # covering 20 pixels of an object, or of a label's line, costs as much as a pixel further away


@dc.dataclass(frozen=True)
class Label:
    """Lines of text that name the point `anchor` (pixels); `chosen` labels are drawn on red."""

    lines: tuple[str, ...]
    anchor: tuple[float, float]
    chosen: bool = False

    def size(self) -> tuple[int, int]:
        width = max(cv2.getTextSize(line, FONT, FONT_SCALE, 1)[0][0] for line in self.lines)
        return width + 2 * PADDING, LINE_HEIGHT * len(self.lines) + 2 * PADDING


def rgb_of(image) -> np.ndarray:
    """The RGB pixels (height x width x 3, uint8) of a Drake ImageRgba8U."""
    return np.array(image.data[:, :, :3], copy=True)


def write_png(path: Path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write {path}")


def png_bytes(rgb: np.ndarray) -> bytes:
    ok, data = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:
        raise OSError("could not encode the image as PNG")
    return data.tobytes()


def global_overlay(rgb: np.ndarray, objects, scenario: Scenario, chosen: str | None = None,
                   hook: str | None = None, handle: str | None = None) -> np.ndarray:
    """The global camera's image `rgb` of `scenario`, marked with `objects`, the tool `chosen`, its `hook` and the
    grasp of its `handle`."""
    camera = scenario.global_camera
    return marked_image(rgb, objects, camera_model(camera), global_camera_pose(camera), scene_knowledge(scenario),
                        chosen, hook, handle)


def write_global_overlay(path: Path, rgb: np.ndarray, objects, scenario: Scenario, chosen: str | None = None,
                         hook: str | None = None, handle: str | None = None) -> None:
    """Writes global_overlay(...) as a PNG."""
    write_png(path, global_overlay(rgb, objects, scenario, chosen, hook, handle))


def marked_image(rgb: np.ndarray, objects: list[DetectedObject], camera: CameraModel, X_WC, knowledge: Knowledge,
                 chosen: str | None = None, hook: str | None = None, handle: str | None = None) -> np.ndarray:
    """A copy of the image with each object's corners marked where its top face is and its label, the tool
    `chosen` framed, its `hook` outlined and the grasp point of its `handle` (the grasp, world.pl's
    <tool>_grasp_<k>; None: grasp 1) marked."""
    marked = np.array(rgb, copy=True)
    tubes = [o.world_box() for o in objects if o.kind == "tube"]
    for thing in objects:
        z = _top_height(thing, tubes, knowledge)
        _dots(marked, plane_to_pixels(thing.corners(), z, camera, X_WC), 5, (MIN_CORNER, OTHER_CORNER, MAX_CORNER))
        for box in (thing.handle, *(h.box for h in thing.hooks)) if thing.kind == "tool" else ():
            _dots(marked, _part_pixels(thing, box, z, camera, X_WC), 2, (PART_CORNER,) * 3)
        if thing.free_space is not None:
            _dots(marked, _part_pixels(thing, thing.free_space, knowledge.tube_floor_z, camera, X_WC), 3,
                  (FREE_SPACE_CORNER,) * 3)
        if thing.id == chosen:
            corners = plane_to_pixels(thing.corners(), z, camera, X_WC)
            cv2.polylines(marked, [_outset(corners, 6).astype(np.int32)], True, CHOSEN_FRAME, 2, cv2.LINE_AA)
            for k, part in enumerate(thing.hooks, 1):
                if f"{thing.id}_hook_{k}" == hook:
                    cv2.polylines(marked, [_part_pixels(thing, part.box, z, camera, X_WC).round().astype(np.int32)],
                                  True, CHOSEN_FRAME, 2, cv2.LINE_AA)
            u, v = _grasp_pixel(thing, handle, z, camera, X_WC)
            cv2.drawMarker(marked, (int(round(u)), int(round(v))), CHOSEN_FRAME, cv2.MARKER_TILTED_CROSS, 14, 2,
                           cv2.LINE_AA)
    labels = object_labels(objects, camera, X_WC, knowledge, chosen, hook, handle)
    for label, rect in zip(labels, label_layout(labels, object_mask(marked.shape, objects, camera, X_WC, knowledge)),
                           strict=True):
        _draw_label(marked, label, rect)
    return marked


def object_labels(objects: list[DetectedObject], camera: CameraModel, X_WC, knowledge: Knowledge,
                  chosen: str | None = None, hook: str | None = None, handle: str | None = None) -> list[Label]:
    """The labels of an image: the chosen tool's first (its own, its hook's and its grasp's), then the others in
    record order, each naming its object's centre, a hook's centre or the grasp point."""
    tubes = [o.world_box() for o in objects if o.kind == "tube"]
    labels, first = [], []
    for thing in objects:
        z = _top_height(thing, tubes, knowledge)
        centre = plane_to_pixels(thing.pose.apply(np.array([thing.extent.center])), z, camera, X_WC)[0]
        name = thing.id if thing.id == thing.kind else f"{thing.id} ({thing.kind})"
        lines = [name]
        if thing.kind == "tool":
            lines += [f"hook_{k} {h.end}-{h.side}" for k, h in enumerate(thing.hooks, 1)] or ["stick"]
        if thing.id != chosen:
            labels.append(Label(tuple(lines), tuple(centre)))
            continue
        first.append(Label((f"{lines[0]}: chosen", *lines[1:]), tuple(centre), chosen=True))
        for k, part in enumerate(thing.hooks, 1):
            if f"{thing.id}_hook_{k}" == hook:
                middle = _part_pixels(thing, part.box, z, camera, X_WC).mean(axis=0)
                first.append(Label((f"chosen hook_{k}",), tuple(middle), chosen=True))
        grasp = grasp_of(handle)[1] if handle else 1
        first.append(Label((f"grasp {grasp}",), _grasp_pixel(thing, handle, z, camera, X_WC), chosen=True))
    return first + labels


def label_layout(labels: list[Label], covered: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Each label's rectangle (x0, y0, x1, y1), pixels, in the image whose pixels the objects cover are True in
    `covered`: inside the image, overlapping no other label nor any point a label names (by ANCHOR_CLEARANCE), its
    line to its point crossing no other label; as near its own point as it can be while covering as little of the
    objects and of the other labels' lines as it can. Labels are placed in order, each at the least cost of the
    places on a GRID left free."""
    height, width = covered.shape
    taken = np.zeros((height, width), np.uint8)  # no label may cover these
    for label in labels:
        cv2.circle(taken, _pixel(label.anchor), ANCHOR_CLEARANCE, 1, -1)
    avoided = covered.astype(np.uint8)  # a label covers these at a cost
    rects = []
    for label in labels:
        w, h = (min(a, b) for a, b in zip(label.size(), (width, height), strict=True))
        xs, ys = np.meshgrid(np.arange(0, width - w + 1, GRID), np.arange(0, height - h + 1, GRID))
        blocked = _box_sums(_integral(taken), xs, ys, w, h)
        ax, ay = label.anchor
        dx = np.maximum(0, np.maximum(xs - ax, ax - (xs + w)))
        dy = np.maximum(0, np.maximum(ys - ay, ay - (ys + h)))
        cost = COVER_COST * _box_sums(_integral(avoided), xs, ys, w, h) + np.hypot(dx, dy)
        rect = None
        for k in np.argsort(np.where(blocked > 0, np.inf, cost), axis=None):
            if blocked.flat[k] > 0:
                break
            x0, y0 = int(xs.flat[k]), int(ys.flat[k])
            if not _crosses(taken, leader((x0, y0, x0 + w, y0 + h), label.anchor), label.anchor):
                rect = (x0, y0, x0 + w, y0 + h)
                break
        if rect is None:  # no free place: the least crowded one
            k = np.argmin(blocked + cost / (1 + cost.max()))
            rect = (int(xs.flat[k]), int(ys.flat[k]), int(xs.flat[k]) + w, int(ys.flat[k]) + h)
        rects.append(rect)
        x0, y0, x1, y1 = rect
        taken[y0:y1, x0:x1] = 1
        cv2.line(avoided, *leader(rect, label.anchor), 1, 3)
    return rects


def _crosses(taken: np.ndarray, line, anchor) -> bool:
    """Whether the line passes over a pixel of `taken` away from its own anchor's clearance."""
    (x0, y0), (x1, y1) = line
    steps = max(abs(x1 - x0), abs(y1 - y0))
    if steps == 0:
        return False
    t = np.linspace(0.0, 1.0, steps + 1)
    xs, ys = np.round(x0 + t * (x1 - x0)).astype(int), np.round(y0 + t * (y1 - y0)).astype(int)
    away = np.hypot(xs - anchor[0], ys - anchor[1]) > ANCHOR_CLEARANCE + 1
    return bool(taken[ys[away], xs[away]].any())


def leader(rect: tuple[int, int, int, int], anchor: tuple[float, float]) -> tuple[tuple[int, int], tuple[int, int]]:
    """The line from a label's rectangle, at its point nearest the anchor, to the anchor."""
    x0, y0, x1, y1 = rect
    ax, ay = anchor
    return (int(np.clip(ax, x0, x1 - 1)), int(np.clip(ay, y0, y1 - 1))), _pixel(anchor)


def _draw_label(image, label: Label, rect) -> None:
    x0, y0, x1, y1 = rect
    start, end = leader(rect, label.anchor)
    colour = CHOSEN_FRAME if label.chosen else (255, 255, 255)
    cv2.line(image, start, end, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.line(image, start, end, colour, 1, cv2.LINE_AA)
    cv2.circle(image, end, 3, colour, -1, cv2.LINE_AA)
    patch = image[y0:y1, x0:x1]
    background = np.array(CHOSEN_BACKGROUND if label.chosen else LABEL_BACKGROUND, np.float32)
    image[y0:y1, x0:x1] = (0.25 * patch + 0.75 * background).astype(np.uint8)
    for k, line in enumerate(label.lines):
        baseline = y0 + PADDING + LINE_HEIGHT * (k + 1) - 4
        cv2.putText(image, line, (x0 + PADDING, baseline), FONT, FONT_SCALE, (255, 255, 255), 1, cv2.LINE_AA)


def object_mask(shape, objects, camera, X_WC, knowledge) -> np.ndarray:
    """The pixels the objects' footprints cover, at their tops."""
    mask = np.zeros(shape[:2], np.uint8)
    tubes = [o.world_box() for o in objects if o.kind == "tube"]
    for thing in objects:
        corners = plane_to_pixels(thing.corners(), _top_height(thing, tubes, knowledge), camera, X_WC)
        cv2.fillPoly(mask, [corners.round().astype(np.int32)], 1)
    return mask.astype(bool)


def _integral(mask: np.ndarray) -> np.ndarray:
    return cv2.integral(mask.astype(np.uint8), sdepth=cv2.CV_32S)


def _box_sums(integral: np.ndarray, xs, ys, w: int, h: int) -> np.ndarray:
    """The sums of the mask over the w x h boxes whose top-left corners are (xs, ys)."""
    return integral[ys + h, xs + w] - integral[ys, xs + w] - integral[ys + h, xs] + integral[ys, xs]


def _pixel(point) -> tuple[int, int]:
    return int(round(point[0])), int(round(point[1]))


def _outset(corners: np.ndarray, pixels: float) -> np.ndarray:
    """A quadrilateral grown by `pixels` away from its centre."""
    centre = corners.mean(axis=0)
    away = corners - centre
    return corners + pixels * away / np.maximum(np.linalg.norm(away, axis=1, keepdims=True), 1e-9)


def _part_pixels(thing: DetectedObject, box: Box2, z: float, camera, X_WC) -> np.ndarray:
    return plane_to_pixels(thing.pose.apply(box_corners(box)), z, camera, X_WC)


def _grasp_pixel(tool: DetectedObject, handle: str | None, z: float, camera, X_WC) -> tuple[float, float]:
    held = in_grasp(tool, grasp_of(handle)[1] if handle else 1)
    u, v = plane_to_pixels(held.pose.apply(np.array([grasp_point(held.handle)])), z, camera, X_WC)[0]
    return float(u), float(v)


def _top_height(thing: DetectedObject, tubes: list[Box2], knowledge: Knowledge) -> float:
    if thing.kind in ("tool", "unknown"):  # an unknown shape is taken to be as flat as the tools
        return knowledge.table_z + knowledge.tool_thickness
    if thing.kind == "tube":
        return knowledge.tube_top_z
    if thing.kind == "wall":
        return knowledge.table_z + knowledge.wall_size[2]
    if thing.kind == "zone":
        return knowledge.table_z + knowledge.zone_size[2]
    x, y = thing.pose.x, thing.pose.y
    inside = any(t.x_min < x < t.x_max and t.y_min < y < t.y_max for t in tubes)
    return (knowledge.tube_floor_z if inside else knowledge.table_z) + knowledge.cube_size


def _dots(image, points: np.ndarray, radius: int, colours) -> None:
    """Dots at a rectangle's corners in pixels (box_corners' order: counter-clockwise from the min corner of the
    object's frame): the min corner, the two others, the max corner."""
    for (u, v), colour in zip(points, (colours[0], colours[1], colours[2], colours[1]), strict=True):
        cv2.circle(image, (int(round(u)), int(round(v))), radius, colour, thickness=-1, lineType=cv2.LINE_AA)
