"""Primitive records built in code, for the tests of the abstract layer.

Geometry (metres, W): the tube's outer box is x 0.60..0.90, y -0.12..0.02 and its free floor
x 0.60..0.89, y -0.11..0.01. The cube (0.05 side) sits 0.08 behind the mouth (x 0.68..0.73) against
the left (y -0.04..0.01) or the right wall (y -0.11..-0.06). The tools lie on the table: handles
0.30 x 0.02 along x, hooks 0.05-0.06 long across and 0.02-0.03 wide.
"""

from dataclasses import replace

from systems.messages import ActiveAction, Box2, DetectedObject, Hook, Pose2, PrimitiveStates, Term
from systems.planner import default_hypothesis

TUBE = DetectedObject.square_to_world("tube", "tube", Box2(0.60, -0.12, 0.90, 0.02),
                                      free_space=Box2(0.60, -0.11, 0.89, 0.01))
CUBE_LEFT = DetectedObject.square_to_world("cube", "cube", Box2(0.68, -0.04, 0.73, 0.01))
CUBE_RIGHT = DetectedObject.square_to_world("cube", "cube", Box2(0.68, -0.11, 0.73, -0.06))
CUBE_DEEP = DetectedObject.square_to_world("cube", "cube", Box2(0.83, -0.04, 0.88, 0.01))
CUBE_OUT = DetectedObject.square_to_world("cube", "cube", Box2(0.50, -0.04, 0.55, 0.01))


def tool(tool_id, handle, hooks=(), dx=0.0, dy=0.0):
    """A tool from its handle box and (box, end, side) hooks, moved by (dx, dy)."""
    def moved(c):
        return Box2(c[0] + dx, c[1] + dy, c[2] + dx, c[3] + dy)
    boxes = [moved(handle)] + [moved(box) for box, _, _ in hooks]
    outline = Box2(min(b.x_min for b in boxes), min(b.y_min for b in boxes),
                   max(b.x_max for b in boxes), max(b.y_max for b in boxes))
    return DetectedObject.square_to_world("tool", tool_id, outline, handle=boxes[0],
                                          hooks=tuple(Hook(moved(box), end, side) for box, end, side in hooks))


HOOK_LEFT_BACK = dict(handle=(0.42, -0.32, 0.72, -0.30), hooks=[((0.69, -0.30, 0.72, -0.25), "back", "left")])
HOOK_RIGHT_BACK = dict(handle=(0.42, -0.42, 0.72, -0.40), hooks=[((0.69, -0.47, 0.72, -0.42), "back", "right")])
T_BACK = dict(handle=(0.42, -0.50, 0.72, -0.48),
              hooks=[((0.69, -0.48, 0.72, -0.43), "back", "left"), ((0.69, -0.55, 0.72, -0.50), "back", "right")])
STICK = dict(handle=(0.42, -0.58, 0.72, -0.56))
HOOK_LEFT_FRONT = dict(handle=(0.42, -0.64, 0.72, -0.62), hooks=[((0.42, -0.62, 0.45, -0.56), "front", "left")])


def tool_set():
    return (tool("tool_1", **HOOK_LEFT_BACK), tool("tool_2", **HOOK_RIGHT_BACK), tool("tool_3", **T_BACK),
            tool("tool_4", **STICK), tool("tool_5", **HOOK_LEFT_FRONT))


def record(cube=CUBE_LEFT, tools=None, held=None, grasp=1):
    """The tube, the cube and the tools; `held` the tool in the gripper, in `grasp`."""
    return PrimitiveStates(time=1.0, objects=(TUBE, cube) + (tool_set() if tools is None else tools),
                           held_tool=held, held_grasp=grasp if held is not None else None)


def lit(name, *args):
    return Term(name, args)


HYPOTHESIS = default_hypothesis("tube")  # the paper's tool_pose clause
POSITION = ActiveAction(name="position_tool", args=("tool_1", "tool_1_hook_1", "cube", "tube"), index=2, step=3,
                        plan_status="running", hypothesis=HYPOTHESIS)


def moved_rigidly(states: PrimitiveStates, X_WS: Pose2) -> PrimitiveStates:
    """The record with the whole scene moved by X_WS: each object's frame X_WO becomes X_WS X_WO (its boxes stay
    in its own frame)."""
    return replace(states, objects=tuple(replace(o, pose=X_WS.compose(o.pose)) for o in states.objects))
