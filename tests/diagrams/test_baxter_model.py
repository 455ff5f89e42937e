"""The Baxter model: generated from the facts table, parses, and its kinematics match the table."""

import importlib.util

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant

from diagrams.scenario import MODELS_DIR
from diagrams.station import AddBaxter
from systems.baxter_names import BAXTER_JOINTS, FINGER_JOINTS, LEFT_ARM_JOINTS, RIGHT_ARM_JOINTS


def load_generator():
    script = MODELS_DIR / "baxter" / "generate_baxter_urdf.py"
    spec = importlib.util.spec_from_file_location("generate_baxter_urdf", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def baxter():
    plant = MultibodyPlant(0.0)
    model = AddBaxter(plant)
    plant.Finalize()
    return plant, model, plant.CreateDefaultContext()


def test_committed_urdf_is_what_the_generator_writes():
    generator = load_generator()
    assert generator.URDF_PATH.read_text() == generator.baxter_urdf()


def test_joints_actuators_and_coupled_fingers(baxter):
    plant, model, _ = baxter
    assert plant.num_positions(model) == 16
    assert plant.num_actuators(model) == 16
    assert plant.num_constraints() == 1  # the r finger mimics the l finger
    actuated = {plant.get_joint_actuator(i).joint().name() for i in plant.GetJointActuatorIndices(model)}
    assert actuated == set(BAXTER_JOINTS)
    # baxter.state lists the joints in BAXTER_JOINTS order.
    starts = [plant.GetJointByName(name).position_start() for name in BAXTER_JOINTS]
    assert starts == sorted(starts)


@pytest.mark.parametrize("side", ["right", "left"])
def test_arm_limits_match_the_table(baxter, side):
    plant, _, _ = baxter
    expected = {  # lower, upper, velocity, effort [baxter_kinematics.md 3, 12.2]
        "s0": (-1.70167993878, 1.70167993878, 1.5, 50.0), "s1": (-2.147, 1.047, 1.5, 100.0),
        "e0": (-3.05417993878, 3.05417993878, 1.5, 50.0), "e1": (-0.05, 2.618, 1.5, 50.0),
        "w0": (-3.059, 3.059, 4.0, 15.0), "w1": (-1.57079632679, 2.094, 4.0, 15.0), "w2": (-3.059, 3.059, 4.0, 15.0)}
    joints = RIGHT_ARM_JOINTS if side == "right" else LEFT_ARM_JOINTS
    for name in joints:
        joint = plant.GetJointByName(name)
        lower, upper, velocity, effort = expected[name.split("_")[1]]
        assert joint.position_lower_limits()[0] == pytest.approx(lower)
        assert joint.position_upper_limits()[0] == pytest.approx(upper)
        assert joint.velocity_upper_limits()[0] == pytest.approx(velocity)
        assert plant.GetJointActuatorByName(f"{name}_motor").effort_limit() == pytest.approx(effort)


def test_finger_stroke_and_force_limit(baxter):
    plant, _, _ = baxter
    left, right = (plant.GetJointByName(name) for name in FINGER_JOINTS)
    assert (left.position_lower_limits()[0], left.position_upper_limits()[0]) == pytest.approx((0.0, 0.020833))
    assert (right.position_lower_limits()[0], right.position_upper_limits()[0]) == pytest.approx((-0.020833, 0.0))
    for name in FINGER_JOINTS:
        assert plant.GetJointActuatorByName(f"{name}_motor").effort_limit() == pytest.approx(20.0)


@pytest.mark.parametrize("frame, p_expected", [
    ("right_hand", (0.79746, -0.99246, 0.32098)),
    ("right_gripper", (0.88231, -1.07732, 0.32098)),
    ("right_hand_camera", (0.81680, -0.99484, 0.28273)),
    ("r_gripper_l_finger_tip", (0.88673, -1.07290, 0.32098)),
    ("left_hand", (0.79746, 0.99246, 0.32098)),
])
def test_forward_kinematics_at_zero_matches_the_table(baxter, frame, p_expected):
    plant, _, context = baxter
    plant.SetPositions(context, np.zeros(plant.num_positions()))
    p = plant.GetFrameByName(frame).CalcPoseInWorld(context).translation()
    assert np.max(np.abs(p - p_expected)) < 1e-5


def test_gripper_inertias_are_physical(baxter):
    plant, _, _ = baxter
    for name in ("right_gripper_base", "r_gripper_l_finger", "r_gripper_r_finger", "r_gripper_l_finger_tip"):
        body = plant.GetBodyByName(name)
        inertia = body.default_spatial_inertia()
        assert inertia.IsPhysicallyValid()
        # Radius of gyration of a few centimetres, not the table's placeholder metre [8].
        rotational = inertia.CalcRotationalInertia().CopyToFullMatrix3()
        assert np.sqrt(np.max(np.linalg.eigvalsh(rotational)) / body.default_mass()) < 0.06
