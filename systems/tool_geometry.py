"""Where and how the gripper takes a tool: shared by the behaviours (from the global view), the visual servo (from
the wrist view) and the layouts' reach checks, so that all aim at the same grasp.

The hand takes a tool in one of two grasps (systems/messages.py's GRASPS): near the -x end of the tool's frame T
(grasp 1) or near its +x end (grasp 2). Each grasp has its frame, T or T turned half a turn, whose -x end is the one
the hand takes: the grasp point, the gripper's yaw and the placement are all the grasp frame's.
"""

import dataclasses
import math

from systems.messages import OTHER_SIDE, Box2, DetectedObject, Hook, Pose2, wrap_angle

_OTHER_END = {"back": "front", "front": "back", "middle": "middle"}

# Along the handle from its front end (-x), far enough from a hook at that end to leave room for the fingers.
GRASP_OFFSET = 0.10


def grasp_height(thickness: float) -> float:
    """How high above a tool's base the gripper frame is when it takes the tool. The fingertips reach 3.5 mm
    past the frame [baxter_kinematics.md 7.2], so they end 4.5 mm below the handle's mid-height: 3 mm above
    the table for a 15 mm handle."""
    return thickness / 2 - 0.001


def grasp_point(handle: Box2) -> tuple[float, float]:
    """The point of the handle's centre line where the fingers close, in the frame of the handle's box (the tool's
    own, or W for a handle seen square to W). Only the handle's front end and centre line matter, so a handle seen
    in part (the wrist camera's view, cut by the gripper) gives the same point as the whole handle."""
    return handle.x_min + GRASP_OFFSET, handle.center[1]


def grasp_yaw(tool_yaw: float, tube_yaw: float = 0.0) -> float:
    """The gripper's yaw (ArmGoal's) to take a tool whose frame lies at `tool_yaw`: along the handle, the fingers
    closing across it, so `tool_yaw` modulo half a turn. The held tool turns with the gripper, and position_tool
    turns it to the tube's yaw (its back end into the tube), so the gripper then turns by the same angle. Of the
    two yaws, the one that turns the wrist least from its middle (the gripper at yaw 0 over the table) at the
    grasp and at the placement: the wrist joint's range (+-175 degrees) then holds both. (The other would put the
    gripper half a turn from the tube's yaw at the placement, past the wrist's limit.)"""
    turn_to_tube = wrap_angle(tube_yaw - tool_yaw)
    return min((wrap_angle(tool_yaw), wrap_angle(tool_yaw + math.pi)),
               key=lambda yaw: max(abs(yaw), abs(yaw + turn_to_tube)))


def in_grasp(tool: DetectedObject, grasp: int) -> DetectedObject:
    """The tool in the frame of its `grasp`: its own frame for grasp 1, turned half a turn for grasp 2 (the hooks'
    ends and sides then the other ones, the hooks in the same order)."""
    if grasp == 1:
        return tool

    def flip(box: Box2) -> Box2:
        return Box2(-box.x_max, -box.y_max, -box.x_min, -box.y_min)

    hooks = tuple(Hook(flip(h.box), _OTHER_END[h.end], OTHER_SIDE[h.side]) for h in tool.hooks)
    return dataclasses.replace(tool, pose=tool.pose.compose(Pose2(0.0, 0.0, math.pi)), extent=flip(tool.extent),
                               handle=flip(tool.handle), hooks=hooks)


def grasp_pose(tool: DetectedObject, tube_yaw: float = 0.0, grasp: int = 1) -> Pose2:
    """Where the gripper takes a tool in `grasp`, in the table plane: over the grasp frame's grasp point, turned by
    grasp_yaw for that frame."""
    held = in_grasp(tool, grasp)
    x, y = held.pose.apply(grasp_point(held.handle))
    return Pose2(float(x), float(y), grasp_yaw(held.pose.yaw, tube_yaw))
