"""The record perception should give, from the plant's body poses and the scenario's known shapes (never shown to
the detector): every object as a DetectedObject, in the frames of docs/conventions.md."""

import math

from pydrake.math import RollPitchYaw

from diagrams.experiments.reach import tool_object
from diagrams.scene_geometry import tube_extent, tube_free_space, wall_extent, zone_extent, zone_pose
from systems.messages import Box2, DetectedObject, Pose2, wrap_angle


def ground_truth(scenario, plant, plant_context) -> dict:
    """{"cube": DetectedObject, "tube": DetectedObject, "tools": {name: DetectedObject}}, the objects named as in the
    scenario (in the reach task "wall" and "zone" in place of "tube", in the scenario's frames). A tool's frame is
    that of a first look (reach.tool_object: docs/conventions.md, "Tool frame"), from its shape and its body's pose;
    each hook's end is the third of the handle its centre is in."""
    def pose(name) -> Pose2:
        X = plant.GetBodyByName(name).EvalPoseInWorld(plant_context)
        x, y, _ = X.translation()
        return Pose2(float(x), float(y), float(RollPitchYaw(X.rotation()).yaw_angle()))

    half = scenario.cube.size / 2
    cube = pose("cube")
    turns = math.floor((cube.yaw + math.pi / 4) / (math.pi / 2))
    cube = DetectedObject("cube", "cube", Pose2(cube.x, cube.y, wrap_angle(cube.yaw - turns * math.pi / 2)),
                          Box2(-half, -half, half, half))
    tools = {placement.name: tool_object(placement.name, scenario.shapes[placement.name], pose(placement.name))
             for placement in scenario.tools}
    if scenario.task == "reach":  # the zone is drawn on the table: where the scenario puts it
        return {"cube": cube, "tools": tools,
                "wall": DetectedObject("wall", "wall", pose("wall"), Box2(*wall_extent(scenario.wall))),
                "zone": DetectedObject("zone", "zone", zone_pose(scenario.zone), Box2(*zone_extent(scenario.zone)))}
    tube = DetectedObject("tube", "tube", pose("tube"), Box2(*tube_extent(scenario.tube)),
                          free_space=Box2(*tube_free_space(scenario.tube)))
    return {"cube": cube, "tube": tube, "tools": tools}
