"""GripperController: opens and closes the right gripper with a force limit and says whether it holds
something (Table 1's "open the gripper" / "close the gripper").

The fingers are the plant's PD-controlled actuators. Closing commands each finger `force_limit / kp` inside
where it is, so the fingers close freely until they meet an object and then squeeze it with that force and no
more. Holding means: commanded closed, fingers at rest, and stopped apart by at least `min_object_width`.
"""

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem

from systems.baxter_names import BAXTER_JOINTS, FINGER_JOINTS, FINGERTIP_OVERLAP
from systems.messages import GripperGoal, GripperStatus

OPEN_WIDTH = 0.04  # metres between the fingers, just inside the 0.0417 stroke


def finger_opening(q_left_finger: float) -> float:
    """The joint-space opening (both fingers' travel) for the left finger's position (the right mirrors it)."""
    return 2.0 * q_left_finger


def closing_command(opening: float, force_limit: float, finger_kp: float) -> float:
    """The opening to command so that each finger pushes with at most `force_limit` newtons."""
    return max(0.0, opening - 2.0 * force_limit / finger_kp)


class GripperController(LeafSystem):
    """Inputs `gripper_goal` (GripperGoal) and `baxter.state`; outputs `gripper.position_command` and
    `gripper_status` (GripperStatus)."""

    def __init__(self, finger_kp: float, force_limit: float = 15.0, min_object_width: float = 0.005,
                 rest_speed: float = 0.002):
        super().__init__()
        self._kp = finger_kp
        self._force_limit = force_limit
        self._min_width = min_object_width
        self._rest_speed = rest_speed
        self._finger_row = BAXTER_JOINTS.index(FINGER_JOINTS[0])
        self._goal = self.DeclareAbstractInputPort("gripper_goal", AbstractValue.Make(GripperGoal()))
        self._state = self.DeclareVectorInputPort("baxter.state", 2 * len(BAXTER_JOINTS))
        self.DeclareVectorOutputPort("gripper.position_command", 1, self._calc_command)
        self.DeclareAbstractOutputPort("gripper_status", lambda: AbstractValue.Make(GripperStatus()),
                                       self._calc_status)

    def _finger(self, context) -> tuple[float, float]:
        """The opening and its rate."""
        x = self._state.Eval(context)
        return finger_opening(x[self._finger_row]), finger_opening(x[len(BAXTER_JOINTS) + self._finger_row])

    def _calc_command(self, context, output: BasicVector) -> None:
        goal = self._goal.Eval(context)
        opening, _ = self._finger(context)
        command = OPEN_WIDTH if goal.command == "open" else closing_command(opening, self._force_limit, self._kp)
        output.SetFromVector([command])

    def _calc_status(self, context, output) -> None:
        goal = self._goal.Eval(context)
        opening, speed = self._finger(context)
        at_rest = abs(speed) < self._rest_speed
        if goal.command == "open":
            settled = at_rest and opening > OPEN_WIDTH - 0.002
            holding = False
        else:
            settled = at_rest
            holding = at_rest and opening - FINGERTIP_OVERLAP >= self._min_width
        output.set_value(GripperStatus(goal.goal_id, goal.command, bool(settled), bool(holding),
                                       float(opening - FINGERTIP_OVERLAP)))
