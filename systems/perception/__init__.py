"""Perception (section 4.2 and Algorithm 1 of the paper): the cube, the tube, the tools and unknown shapes, from the
rendered pixels of the global and the wrist camera, as oriented primitive states (systems/messages.py).

  camera.py            the pinhole camera model: pixels and the scene's horizontal planes
  contours.py          Algorithm 1, steps 1 to 4 (smoothing, edges, contours) and the objects' silhouettes
  footprints.py        footprints exact under perspective, in each object's own frame; shape features
  shapes.py            the shape classes (tool, tube, cube, unknown) and the background knowledge they use
  detection.py         Algorithm 1 on one image
  held_tool.py         handles seen from the wrist camera, and the tool in the gripper
  record.py            the record: ids from one look to the next, the global and the wrist camera's looks
  object_detector.py   the ObjectDetector system, and when it looks through each camera

What perception needs of Baxter and the scene (the cameras' models and poses, the heights and sizes of the
objects, the table, a plant for the forward kinematics of the hand) comes in through the constructors as plain
values; nothing here reads the plant's poses.
"""

from systems.perception.camera import CameraModel, Projector, checked_pixels, pixels_to_plane, plane_to_pixels
from systems.perception.detection import View, detect_objects
from systems.perception.object_detector import ObjectDetector
from systems.perception.record import assign_ids, merged_objects, world_record, wrist_record
from systems.perception.shapes import Detection, Knowledge

__all__ = ["CameraModel", "Detection", "Knowledge", "ObjectDetector", "Projector", "View", "assign_ids",
           "checked_pixels", "detect_objects", "merged_objects", "pixels_to_plane", "plane_to_pixels",
           "world_record", "wrist_record"]
