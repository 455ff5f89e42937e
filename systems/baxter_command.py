"""BaxterCommand: the desired state of Baxter's PD-controlled actuators, from the right arm's and the gripper's
commands and the left arm's fixed posture."""

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, LeafSystem

from systems.baxter_names import FINGER_JOINTS, GRIPPER_MAX_OPENING, LEFT_ARM_JOINTS, RIGHT_ARM_JOINTS


class BaxterCommand(LeafSystem):
    """Assembles the desired state of Baxter's PD actuators (in actuator order) from the right arm's desired
    state, the gripper opening, and the left arm's fixed tucked posture."""

    def __init__(self, plant: MultibodyPlant, baxter, left_posture):
        super().__init__()
        self._right = self.DeclareVectorInputPort("right_arm.desired_state", 14)
        self._gripper = self.DeclareVectorInputPort("gripper.position_command", 1)
        names = [plant.get_joint_actuator(i).joint().name() for i in plant.GetJointActuatorIndices(baxter)]
        self._right_rows = [names.index(j) for j in RIGHT_ARM_JOINTS]
        self._left_rows = [names.index(j) for j in LEFT_ARM_JOINTS]
        self._finger_rows = [names.index(j) for j in FINGER_JOINTS]
        self._left_posture = np.asarray(left_posture, dtype=float)
        self._nu = len(names)
        self.DeclareVectorOutputPort("desired_state", 2 * self._nu, self._calc)

    def _calc(self, context, output: BasicVector) -> None:
        right = self._right.Eval(context)
        opening = float(np.clip(self._gripper.Eval(context)[0], 0.0, GRIPPER_MAX_OPENING))
        q, v = np.zeros(self._nu), np.zeros(self._nu)
        q[self._right_rows], v[self._right_rows] = right[:7], right[7:]
        q[self._left_rows] = self._left_posture
        q[self._finger_rows] = [opening / 2, -opening / 2]
        output.SetFromVector(np.concatenate([q, v]))
