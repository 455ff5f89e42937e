"""Where the gripper takes a tool: shared by the behaviours (from the global view) and the visual servo (from
the wrist view), so that both aim at the same point."""

from systems.primitive_states import Box2

# Along the handle from its front end (-x), far enough from a hook at that end to leave room for the fingers.
GRASP_OFFSET = 0.10


def grasp_point(handle: Box2) -> tuple[float, float]:
    """The point of the handle's centre line where the fingers close, in W."""
    return handle.x_min + min(GRASP_OFFSET, handle.width_x / 2), handle.center[1]
