"""Where and how the gripper takes a tool: shared by the behaviours (from the global view), the visual servo (from
the wrist view) and the layouts' reach checks, so that all aim at the same grasp."""

import math

from systems.messages import Box2, DetectedObject, Pose2, wrap_angle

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


def grasp_pose(tool: DetectedObject, tube_yaw: float = 0.0) -> Pose2:
    """Where the gripper takes a tool, in the table plane: over its grasp point, turned by grasp_yaw."""
    x, y = tool.pose.apply(grasp_point(tool.handle))
    return Pose2(float(x), float(y), grasp_yaw(tool.pose.yaw, tube_yaw))
