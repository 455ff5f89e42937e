"""The record perception should give, from the plant's body poses and the scenario's known shapes (never shown to
the detector): every object as a DetectedObject, in the frames of docs/conventions.md."""

import math

from pydrake.math import RollPitchYaw

from systems.messages import Box2, DetectedObject, Hook, Pose2, bounding_box, box_corners, wrap_angle
from systems.perception.shapes import hook_end
from systems.scene_geometry import hook_sides, tool_parts, tube_extent, tube_free_space


def ground_truth(scenario, plant, plant_context) -> dict:
    """{"cube": DetectedObject, "tube": DetectedObject, "tools": {name: DetectedObject}}, the objects named as in the
    scenario. A tool's frame is its body's, turned half a turn if that puts its yaw in (-pi/2, pi/2] (its back end
    the end away from the robot); each hook's end is the third of the handle its centre is in."""
    def pose(name) -> Pose2:
        X = plant.GetBodyByName(name).EvalPoseInWorld(plant_context)
        x, y, _ = X.translation()
        return Pose2(float(x), float(y), float(RollPitchYaw(X.rotation()).yaw_angle()))

    half = scenario.cube.size / 2
    cube = pose("cube")
    turns = math.floor((cube.yaw + math.pi / 4) / (math.pi / 2))
    cube = DetectedObject("cube", "cube", Pose2(cube.x, cube.y, wrap_angle(cube.yaw - turns * math.pi / 2)),
                          Box2(-half, -half, half, half))
    tube = DetectedObject("tube", "tube", pose("tube"), Box2(*tube_extent(scenario.tube)),
                          free_space=Box2(*tube_free_space(scenario.tube)))
    tools = {placement.name: tool_truth(placement.name, scenario.shapes[placement.name], pose(placement.name))
             for placement in scenario.tools}
    return {"cube": cube, "tube": tube, "tools": tools}


def tool_truth(name: str, shape, X_WB: Pose2, turn: bool | None = None) -> DetectedObject:
    """The tool of shape `shape` whose body is at X_WB, in its frame T (`turn`: half a turn from the body's; None:
    if that puts its yaw in (-pi/2, pi/2])."""
    if turn is None:
        turn = not -math.pi / 2 < X_WB.yaw <= math.pi / 2

    def in_T(box) -> Box2:
        b = Box2(*box)
        return Box2(-b.x_max, -b.y_max, -b.x_min, -b.y_min) if turn else b

    parts = dict(tool_parts(shape))
    handle = in_T(parts["handle"])
    hooks = []
    for k, hook in enumerate(shape.hooks):
        for side in hook_sides(hook):
            box = in_T(parts[f"hook{k}_{side}"])
            hooks.append(Hook(box, hook_end(handle, box.center[0]),
                              side if not turn else ("right" if side == "left" else "left")))
    extent = bounding_box([corner for b in (handle, *(h.box for h in hooks)) for corner in box_corners(b)])
    pose = X_WB.compose(Pose2(0.0, 0.0, math.pi)) if turn else X_WB
    return DetectedObject("tool", name, pose, extent, handle=handle, hooks=tuple(hooks))
