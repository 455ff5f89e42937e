"""Shows the abstract layer in Meshcat: a marker over Baxter's head whose colour is the active action, and the
tool pose the constraint solver planned, drawn as a translucent handle. Both are recorded, so they play back
in the HTML replay too.

Colours: find_tool yellow, grip_tool orange, position_tool blue, pull_cube green, move_tool_away purple,
ungrip_tool grey; white while planning, bright green when the plan is complete, red when it failed.
"""

from pydrake.common.value import AbstractValue
from pydrake.geometry import Box, Meshcat, Rgba, Sphere
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import EventStatus, LeafSystem

from systems.messages import ActiveAction, PrimitiveGoal

ACTION_COLORS = {
    "find_tool": Rgba(1.0, 0.85, 0.1, 1), "grip_tool": Rgba(1.0, 0.5, 0.0, 1),
    "position_tool": Rgba(0.2, 0.4, 1.0, 1), "pull_cube": Rgba(0.1, 0.7, 0.2, 1),
    "move_tool_away": Rgba(0.6, 0.2, 0.8, 1), "ungrip_tool": Rgba(0.6, 0.6, 0.6, 1),
}
STATUS_COLORS = {"waiting": Rgba(1, 1, 1, 1), "complete": Rgba(0.3, 1.0, 0.3, 1), "failed": Rgba(1, 0, 0, 1),
                 "no_plan": Rgba(1, 0, 0, 1)}
MARKER = "/tool_use/active_action"
PLANNED_POSE = "/tool_use/planned_tool_pose"
MARKER_POSITION = [0.1, 0.0, 1.0]


def marker_color(active: ActiveAction) -> Rgba:
    if active.plan_status == "running":
        return ACTION_COLORS.get(active.name, Rgba(1, 1, 1, 1))
    return STATUS_COLORS.get(active.plan_status, Rgba(1, 1, 1, 1))


class ActionDisplay(LeafSystem):
    """Inputs `active_action` and `primitive_goal`; draws in `meshcat` at `rate` Hz."""

    def __init__(self, meshcat: Meshcat, table_z: float, rate: float = 10.0):
        super().__init__()
        self._meshcat = meshcat
        self._table_z = table_z
        self._active = self.DeclareAbstractInputPort("active_action", AbstractValue.Make(ActiveAction()))
        self._goal = self.DeclareAbstractInputPort("primitive_goal", AbstractValue.Make(PrimitiveGoal()))
        meshcat.SetObject(MARKER, Sphere(0.06), Rgba(1, 1, 1, 1))
        meshcat.SetTransform(MARKER, RigidTransform(MARKER_POSITION))
        self.DeclarePeriodicPublishEvent(1.0 / rate, 0.0, self._publish)

    def _publish(self, context) -> EventStatus:
        t = context.get_time()
        active = self._active.Eval(context)
        color = marker_color(active)
        self._meshcat.SetProperty(MARKER, "color", [color.r(), color.g(), color.b(), color.a()], t)
        goal = self._goal.Eval(context)
        shown = goal.solved and goal.tool_pose is not None and active.name == "position_tool"
        if shown:
            box, X_WT = goal.handle, goal.tool_pose
            self._meshcat.SetObject(PLANNED_POSE, Box(box.width_x, box.width_y, 0.015), Rgba(0.2, 0.4, 1.0, 0.35))
            p_WH = X_WT.apply(box.center)
            self._meshcat.SetTransform(PLANNED_POSE, RigidTransform(RotationMatrix.MakeZRotation(X_WT.yaw),
                                                                    [*p_WH, self._table_z + 0.02]), t)
        self._meshcat.SetProperty(PLANNED_POSE, "visible", bool(shown), t)
        return EventStatus.Succeeded()
