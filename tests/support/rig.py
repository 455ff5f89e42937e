"""A station and an ObjectDetector with its own context, whose inputs are fixed to what the station shows before each
look (CreateDefaultContext and FixValue, no simulation): the perception tests' rig."""

from pydrake.math import RigidTransform, RotationMatrix

from diagrams.station import MakeStation
from diagrams.system_config import MakeObjectDetector
from systems.arm_kinematics import R_WG_DOWN, right_arm_indices, solve_gripper_pose
from systems.baxter_names import FINGER_JOINTS, FINGERTIP_OVERLAP

PORTS = ("global_camera.rgb_image", "wrist_camera.rgb_image", "baxter.state")


class Rig:
    def __init__(self, scenario):
        self.scenario = scenario
        self.station = MakeStation(scenario)
        self.station_context = self.station.CreateDefaultContext()
        self.plant = self.station.GetSubsystemByName("plant")
        self.plant_context = self.plant.GetMyMutableContextFromRoot(self.station_context)
        self.detector = MakeObjectDetector(scenario)
        self.context = self.detector.CreateDefaultContext()

    def fix_inputs(self):
        for port in PORTS:
            self.detector.GetInputPort(port).FixValue(self.context, self.station.GetOutputPort(port).Eval(
                self.station_context))

    def look(self):
        """The record after a look with both cameras at what the station shows now."""
        self.fix_inputs()
        self.detector.ExecuteForcedEvents(self.context, publish=False)
        return self.record()

    def record(self):
        return self.detector.GetOutputPort("primitive_states").Eval(self.context)

    def put_gripper(self, X_WG: RigidTransform):
        q = self.plant.GetPositions(self.plant_context)
        result = solve_gripper_pose(self.plant, q, X_WG)
        assert result.success, result.reason
        q[right_arm_indices(self.plant)] = result.q
        self.plant.SetPositions(self.plant_context, q)

    def put_gripper_down(self, x, y, height, yaw=0.0):
        """The gripper pointing down at (x, y), `height` above the table, turned by `yaw` about z."""
        self.put_gripper(RigidTransform(RotationMatrix.MakeZRotation(yaw) @ R_WG_DOWN,
                                        [x, y, self.scenario.table.top_z + height]))

    def set_finger_gap(self, gap):
        opening = gap + FINGERTIP_OVERLAP
        for joint, q in zip(FINGER_JOINTS, (opening / 2, -opening / 2), strict=True):
            self.plant.GetJointByName(joint).set_translation(self.plant_context, q)

    def move_body(self, name, X_WB):
        """The free body `name` to X_WB (a RigidTransform, or a position)."""
        X_WB = X_WB if isinstance(X_WB, RigidTransform) else RigidTransform(X_WB)
        self.plant.SetFreeBodyPose(self.plant_context, self.plant.GetBodyByName(name), X_WB)

    def frame(self, name) -> RigidTransform:
        return self.plant.GetFrameByName(name).CalcPoseInWorld(self.plant_context)

    def truth(self, ground_truth):
        return ground_truth(self.scenario, self.plant, self.plant_context)
