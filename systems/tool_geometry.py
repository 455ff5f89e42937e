"""Where the gripper takes a tool: shared by the behaviours (from the global view) and the visual servo (from
the wrist view), so that both aim at the same point."""

from systems.messages import Box2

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
