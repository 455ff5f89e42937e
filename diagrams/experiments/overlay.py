"""The paper's Fig. 4: a camera image marked with the objects perception reported in it. Each object gets a dot
at each corner of its box (the min corner and the max corner larger), its id and class beside it, and for a
tool its hooks, numbered as the translator names them (<tool>_hook_<N>, N in record order); the chosen tool,
when given, is framed."""

from pathlib import Path

import cv2
import numpy as np

from diagrams.scenario import Scenario
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.messages import Box2, DetectedObject, box_corners
from systems.perception.camera import CameraModel, plane_to_pixels
from systems.perception.shapes import Knowledge

# RGB colours of the marks.
MIN_CORNER, MAX_CORNER, OTHER_CORNER = (255, 230, 0), (0, 230, 255), (255, 255, 255)
PART_CORNER, FREE_SPACE_CORNER, CHOSEN_FRAME = (255, 0, 255), (0, 200, 0), (255, 60, 60)


def rgb_of(image) -> np.ndarray:
    """The RGB pixels (height x width x 3, uint8) of a Drake ImageRgba8U."""
    return np.array(image.data[:, :, :3], copy=True)


def write_png(path: Path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write {path}")


def write_global_overlay(path: Path, rgb: np.ndarray, objects, scenario: Scenario, chosen: str | None = None) -> None:
    """Writes the global camera's image `rgb` of `scenario`, marked with `objects`, as a PNG."""
    camera = scenario.global_camera
    write_png(path, marked_image(rgb, objects, camera_model(camera), global_camera_pose(camera),
                                 scene_knowledge(scenario), chosen))


def marked_image(rgb: np.ndarray, objects: list[DetectedObject], camera: CameraModel, X_WC, knowledge: Knowledge,
                 chosen: str | None = None) -> np.ndarray:
    """A copy of the image with each object's corners marked where its top face is, its id and class, and
    the tool `chosen` framed."""
    marked = np.array(rgb, copy=True)
    tubes = [o.world_box() for o in objects if o.kind == "tube"]
    for index, thing in enumerate(objects):
        z = _top_height(thing, tubes, knowledge)
        _dots(marked, thing.corners(), z, camera, X_WC, 5, (MIN_CORNER, OTHER_CORNER, MAX_CORNER))
        lines = [f"{thing.id} ({thing.kind})" + (" chosen" if thing.id == chosen else "")]
        if thing.kind == "tool":
            for box in (thing.handle, *(h.box for h in thing.hooks)):
                _dots(marked, thing.pose.apply(box_corners(box)), z, camera, X_WC, 2, (PART_CORNER,) * 3)
            lines += [f"hook_{k} {h.end}-{h.side}" for k, h in enumerate(thing.hooks, 1)] or ["stick"]
        if thing.free_space is not None:
            _dots(marked, thing.pose.apply(box_corners(thing.free_space)), knowledge.tube_floor_z, camera, X_WC, 3,
                  (FREE_SPACE_CORNER,) * 3)
        corners = plane_to_pixels(thing.corners(), z, camera, X_WC)
        left, top, bottom = corners[:, 0].min(), corners[:, 1].min(), corners[:, 1].max()
        if thing.id == chosen:
            right = corners[:, 0].max()
            cv2.rectangle(marked, (int(left) - 6, int(top) - 6), (int(right) + 6, int(bottom) + 6), CHOSEN_FRAME, 2,
                          cv2.LINE_AA)
        # The label goes above or below the box, every other one below, so that neighbours' labels do not meet.
        below = index % 2 == 1
        for k, line in enumerate(lines):
            y = bottom + 14 + 12 * k if below else top - 8 - 12 * (len(lines) - 1 - k)
            _text(marked, line, (int(left), int(y)))
    return marked


def _top_height(thing: DetectedObject, tubes: list[Box2], knowledge: Knowledge) -> float:
    if thing.kind in ("tool", "unknown"):  # an unknown shape is taken to be as flat as the tools
        return knowledge.table_z + knowledge.tool_thickness
    if thing.kind == "tube":
        return knowledge.tube_top_z
    x, y = thing.pose.x, thing.pose.y
    inside = any(t.x_min < x < t.x_max and t.y_min < y < t.y_max for t in tubes)
    return (knowledge.tube_floor_z if inside else knowledge.table_z) + knowledge.cube_size


def _dots(image, corners: np.ndarray, z, camera, X_WC, radius: int, colours) -> None:
    """Dots at a rectangle's corners in W (box_corners' order: counter-clockwise from the min corner of the
    object's frame): the min corner, the two others, the max corner."""
    points = plane_to_pixels(corners, z, camera, X_WC)
    for (u, v), colour in zip(points, (colours[0], colours[1], colours[2], colours[1]), strict=True):
        cv2.circle(image, (int(round(u)), int(round(v))), radius, colour, thickness=-1, lineType=cv2.LINE_AA)


def _text(image, text: str, origin) -> None:
    height, width = image.shape[:2]
    (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.35, 1)
    x = int(np.clip(origin[0], 2, width - w - 2))
    y = int(np.clip(origin[1], h + 2, height - 2))
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (255, 255, 255), 1, cv2.LINE_AA)
