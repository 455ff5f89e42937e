"""Names in the Baxter model (models/baxter/baxter.urdf) that the systems refer to."""

RIGHT_ARM_JOINTS = [f"right_{j}" for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2")]
LEFT_ARM_JOINTS = [f"left_{j}" for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2")]
FINGER_JOINTS = ["r_gripper_l_finger_joint", "r_gripper_r_finger_joint"]
# The order of baxter.state, [q(16), v(16)]: the plant numbers the joints depth first along the tree.
BAXTER_JOINTS = RIGHT_ARM_JOINTS + FINGER_JOINTS + LEFT_ARM_JOINTS
GRIPPER_FRAME = "right_gripper"
WRIST_JOINT = "right_w2"  # its axis is the gripper's z
WRIST_CAMERA_FRAME = "right_hand_camera"
# The hard fingertips overlap by 3 mm when the finger joints are at zero, so the gap between them is the
# joints' opening less this [baxter_kinematics.md 7.5].
FINGERTIP_OVERLAP = 0.003
# The joints' opening with both fingers at the ends of their travel: the standard_narrow stroke
# [baxter_kinematics.md 7.2].
GRIPPER_MAX_OPENING = 2 * 0.020833
