"""The marked first look (the paper's Fig. 4): on a crowded table turned every way, the labels never overlap one
another, stay in the image, cover no point a label names, and each one's line ends at its object; the chosen
tool's label comes first and names a point on that tool, and its hook and grasp get labels of their own."""

import cv2
import numpy as np
import pytest

from diagrams.experiments.overlay import label_layout, leader, marked_image, object_labels, object_mask
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.messages import Pose2
from systems.perception.camera import plane_to_pixels

from support.records import moved_rigidly, record

SCENARIO = LoadScenario(MODELS_DIR / "scenarios" / "default.yaml")
CAMERA, X_WC = camera_model(SCENARIO.global_camera), global_camera_pose(SCENARIO.global_camera)
KNOWLEDGE = scene_knowledge(SCENARIO)
CENTRE = Pose2(0.62, -0.30, 0.0)  # the middle of the record's table


def turned(yaw: float):
    """The record's tube, cube and five tools (0.06-0.10 m apart), turned by yaw about the middle of the table."""
    return moved_rigidly(record(), CENTRE.compose(Pose2(0.0, 0.0, yaw)).compose(CENTRE.inverse())).objects


def overlaps(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


@pytest.mark.parametrize("yaw", [0.0, 0.5, 1.6, 2.8, -2.2])
def test_labels_never_overlap_and_each_points_at_its_object(yaw):
    objects = turned(yaw)
    covered = object_mask((CAMERA.height, CAMERA.width), objects, CAMERA, X_WC, KNOWLEDGE)
    labels = object_labels(objects, CAMERA, X_WC, KNOWLEDGE, chosen="tool_3", hook="tool_3_hook_2",
                           handle="tool_3_grasp_2")
    rects = label_layout(labels, covered)
    assert [label.lines[0] for label in labels[:3]] == ["tool_3 (tool): chosen", "chosen hook_2", "grasp 2"]
    assert len(labels) == 3 + len(objects) - 1
    for k, (label, rect) in enumerate(zip(labels, rects, strict=True)):
        x0, y0, x1, y1 = rect
        assert 0 <= x0 < x1 <= CAMERA.width and 0 <= y0 < y1 <= CAMERA.height, rect
        assert not any(overlaps(rect, other) for other in rects[k + 1:]), (label.lines, rect)
        for other in labels:
            ax, ay = other.anchor
            assert not (x0 - 2 < ax < x1 + 2 and y0 - 2 < ay < y1 + 2), (label.lines, other.lines)
        start, end = leader(rect, label.anchor)
        assert end == (round(label.anchor[0]), round(label.anchor[1]))
        assert x0 <= start[0] < x1 and y0 <= start[1] < y1
    # The chosen tool's label names a point on that tool, not a neighbour; its grasp's, the point 0.10 from the end
    # of its handle the hand takes (grasp 2: the +x end).
    tool = next(o for o in objects if o.id == "tool_3")
    grasp = plane_to_pixels(tool.pose.apply([[tool.handle.x_max - 0.10, tool.handle.center[1]]]),
                            KNOWLEDGE.table_z + KNOWLEDGE.tool_thickness, CAMERA, X_WC)[0]
    assert labels[2].anchor == pytest.approx(tuple(grasp))
    polygon = np.float32(plane_to_pixels(tool.corners(), KNOWLEDGE.table_z + KNOWLEDGE.tool_thickness, CAMERA, X_WC))
    assert cv2.pointPolygonTest(polygon, tuple(map(float, labels[0].anchor)), False) >= 0


def test_the_marked_image_keeps_the_cameras_size_and_marks_the_choice():
    objects = turned(0.5)
    plain = np.full((CAMERA.height, CAMERA.width, 3), 90, np.uint8)
    marked = marked_image(plain, objects, CAMERA, X_WC, KNOWLEDGE, "tool_3", "tool_3_hook_2")
    assert marked.shape == plain.shape and (plain == 90).all()
    red = (marked[..., 0] > 200) & (marked[..., 1] < 90) & (marked[..., 2] < 90)
    assert red.sum() > 500  # the frame, the hook's outline, the grasp's cross

