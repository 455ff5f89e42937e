"""Writes baxter.urdf beside this file from the kinematic, inertial and geometric facts of Baxter.

Every number below is taken from ../shared/reference/baxter_kinematics.md (section in brackets) or computed
from it; nothing is copied from Rethink's URDF files. Run `python models/baxter/generate_baxter_urdf.py` after
changing a fact; tests/test_baxter_model.py checks that the committed URDF is what this script writes.

Model: `base` (root, welded to the world by the station), torso and pedestal, both 7-DOF arms, the right
electric parallel gripper (standard_narrow fingers in slot 1 with basic hard tips, the kinetic default [5, 7.1])
and the right hand camera frame. Collision geometry is primitive (cylinders and boxes from section 9); the
robot does not collide with itself (one filter group), only with the world.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

HALF_PI = 1.57079632679
PI = 3.141592653589793

RED = "0.62 0.06 0.06 1"
BLACK = "0.12 0.12 0.13 1"
GREY = "0.55 0.56 0.58 1"


def fmt(values) -> str:
    return " ".join(f"{v:.12g}" for v in values)


# [3] Arm joints, identical on both sides apart from the torso mount [5].
# name, parent suffix, child suffix, origin xyz, origin rpy, lower, upper, velocity, effort
ARM_JOINTS = [
    ("s0", "arm_mount", "upper_shoulder", (0.055695, 0, 0.011038), (0, 0, 0), -1.70167993878, 1.70167993878, 1.5, 50.0),
    ("s1", "upper_shoulder", "lower_shoulder", (0.069, 0, 0.27035), (-HALF_PI, 0, 0), -2.147, 1.047, 1.5, 100.0),
    ("e0", "lower_shoulder", "upper_elbow", (0.102, 0, 0), (HALF_PI, 0, HALF_PI), -3.05417993878, 3.05417993878,
     1.5, 50.0),
    ("e1", "upper_elbow", "lower_elbow", (0.069, 0, 0.26242), (-HALF_PI, -HALF_PI, 0), -0.05, 2.618, 1.5, 50.0),
    ("w0", "lower_elbow", "upper_forearm", (0.10359, 0, 0), (HALF_PI, 0, HALF_PI), -3.059, 3.059, 4.0, 15.0),
    ("w1", "upper_forearm", "lower_forearm", (0.01, 0, 0.2707), (-HALF_PI, -HALF_PI, 0), -HALF_PI, 2.094, 4.0, 15.0),
    ("w2", "lower_forearm", "wrist", (0.115975, 0, 0), (HALF_PI, 0, HALF_PI), -3.059, 3.059, 4.0, 15.0),
]
# s1 carries 100 N·m: the value Rethink raised it to (section 3 note "s1 effort"); the arm's own weight
# needs more than 50 N·m at s1 when the hand reaches the table.
ARM_DAMPING = 0.7

# [8] Inertials: mass, com xyz, ixx ixy ixz iyy iyz izz.
ARM_INERTIALS = {
    "upper_shoulder": (5.70044, (0.01783, 0.00086, 0.19127),
                       (0.04709102262, 0.00012787556, 0.00614870039, 0.03766976455, 0.00078086899, 0.03595988478)),
    "lower_shoulder": (3.22698, (0.06845, 0.00269, -0.00529),
                       (0.01175209419, -0.00030096398, 0.00207675762, 0.0278859752, -0.00018821993, 0.02078749298)),
    "upper_elbow": (4.31272, (-0.00276, 0.00132, 0.18086),
                    (0.02661733557, 0.00029270634, 0.00392189887, 0.02844355207, 0.0010838933, 0.01248008322)),
    "lower_elbow": (2.07206, (0.02611, 0.00159, -0.01117),
                    (0.00711582686, 0.00036036173, 0.0007459496, 0.01318227876, -0.00019663418, 0.00926852064)),
    "upper_forearm": (2.24665, (-0.00168, 0.0046, 0.13952),
                      (0.01667742825, 0.00018403705, 0.00018657629, 0.01675457264, -0.00064732352, 0.0037463115)),
    "lower_forearm": (1.60979, (0.06041, 0.00697, 0.006),
                      (0.00387607152, -0.00044384784, -0.00021115038, 0.00700537914, 0.00015348067, 0.0055275524)),
    "wrist": (0.35093, (0.00198, 0.00125, 0.01855),
              (0.00025289155, 0.00000575311, -0.00000159345, 0.0002688601, -0.00000519818, 0.0003074118)),
    "hand": (0.19125, (0.01093, 0.00042, -0.01532),
             (0.00017588, 0.00000147073, 0.0000243633, 0.00021166377, 0.00000172689, 0.00023745397)),
}

# [9.3, 9.4] Collision primitives fitted to the meshes, in each link frame:
# ("cylinder", radius, length, xyz, rpy) or ("box", size, xyz, rpy). Cylinder axes are the link z axis unless rpy.
ARM_SHAPES = {
    "upper_shoulder": [("cylinder", 0.08, 0.18, (0.02, 0, 0.12), (0, 0, 0)),
                       ("box", (0.223, 0.282, 0.16), (0.0235, 0, 0.289), (0, 0, 0))],
    "lower_shoulder": [("cylinder", 0.076, 0.195, (0, 0, 0), (0, 0, 0))],
    "upper_elbow": [("cylinder", 0.085, 0.18, (0.02, 0, 0.10), (0, 0, 0)),
                    ("box", (0.225, 0.152, 0.126), (0.0205, 0, 0.263), (0, 0, 0))],
    "lower_elbow": [("cylinder", 0.07, 0.19, (0, 0, 0), (0, 0, 0))],
    "upper_forearm": [("cylinder", 0.078, 0.22, (-0.007, 0, 0.09), (0, 0, 0)),
                      ("box", (0.106, 0.046, 0.104), (0.01, -0.008, 0.272), (0, 0, 0))],
    "lower_forearm": [("cylinder", 0.07, 0.17, (0, 0, -0.0015), (0, 0, 0)),
                      ("cylinder", 0.065, 0.123, (0.1065, 0, 0), (0, HALF_PI, 0))],
    "wrist": [("cylinder", 0.0565, 0.085, (0, 0, 0.0965), (0, 0, 0))],
    "hand": [("cylinder", 0.04, 0.0464, (0, 0, -0.0232), (0, 0, 0))],
}
ARM_COLORS = {"upper_shoulder": RED, "lower_shoulder": BLACK, "upper_elbow": RED, "lower_elbow": BLACK,
              "upper_forearm": RED, "lower_forearm": BLACK, "wrist": BLACK, "hand": GREY}

# [3, 4] Torso to arm mount.
ARM_MOUNTS = {"right": ((0.024645, -0.219645, 0.118588), (0, 0, -0.7854)),
              "left": ((0.024645, 0.219645, 0.118588), (0, 0, 0.7854))}

# [7] Right electric gripper: standard_narrow fingers, slot 1, basic hard tips, inner grasp.
GRIPPER_BASE_XYZ = (0, 0, 0.025)
FINGER_STROKE = 0.020833
FINGER_SLOT_Y = 0.011  # slot 1: l finger at y -0.011, r finger at +0.011 [7.2]
FINGER_LENGTH = 0.075
FINGER_WIDTH = 0.01725
FINGER_VELOCITY, FINGER_EFFORT, FINGER_DAMPING = 5.0, 20.0, 0.7
ENDPOINT_Z = 0.095
HAND_CAMERA = ((0.03825, 0.012, 0.015355), (0, 0, -1.57079633))  # [6, 11.1]


def solid_box_inertia(mass: float, size) -> tuple:
    """Inertia of a uniform box about its centre, replacing the placeholder values the facts warn about [8]."""
    a, b, c = size
    return (mass / 12 * (b * b + c * c), 0, 0, mass / 12 * (a * a + c * c), 0, mass / 12 * (a * a + b * b))


GRIPPER_BASE_SIZE = (0.0659, 0.1055, 0.0534)  # mesh extents [7.6]
GRIPPER_BASE_CENTER = (-0.0057, 0, -0.0008)
FINGER_PAD_SIZE = (0.01, 0.0135, 0.075)
FINGER_KNUCKLE_SIZE = (0.01, 0.05, 0.017)
TIP_SIZE = (0.016, 0.0065, 0.037)


# Finger pads and tips are compliant hydroelastic with high friction, so that a grasp holds on a contact
# patch (which resists twisting) instead of a single point.
GRIP_MODULUS = 1.0e6
GRIP_DISSIPATION = 5.0
GRIP_FRICTION = 1.0


def add_grip_contact_properties(collision: ET.Element) -> None:
    properties = ET.SubElement(collision, "drake:proximity_properties")
    ET.SubElement(properties, "drake:compliant_hydroelastic")
    ET.SubElement(properties, "drake:hydroelastic_modulus", value=f"{GRIP_MODULUS:g}")
    ET.SubElement(properties, "drake:hunt_crossley_dissipation", value=f"{GRIP_DISSIPATION:g}")
    ET.SubElement(properties, "drake:mu_dynamic", value=f"{GRIP_FRICTION:g}")
    ET.SubElement(properties, "drake:mu_static", value=f"{GRIP_FRICTION:g}")


class UrdfWriter:
    def __init__(self, name: str):
        self.robot = ET.Element("robot", name=name)
        self.self_collision_members: list[str] = []

    def link(self, name: str, inertial=None, shapes=(), color=GREY, collide=True, grip_surface=False) -> None:
        link = ET.SubElement(self.robot, "link", name=name)
        if inertial is not None:
            mass, com, tensor = inertial
            el = ET.SubElement(link, "inertial")
            ET.SubElement(el, "origin", xyz=fmt(com), rpy="0 0 0")
            ET.SubElement(el, "mass", value=f"{mass:.12g}")
            ixx, ixy, ixz, iyy, iyz, izz = tensor
            ET.SubElement(el, "inertia", ixx=f"{ixx:.12g}", ixy=f"{ixy:.12g}", ixz=f"{ixz:.12g}",
                          iyy=f"{iyy:.12g}", iyz=f"{iyz:.12g}", izz=f"{izz:.12g}")
        for index, shape in enumerate(shapes):
            for tag in ("visual", "collision") if collide else ("visual",):
                el = ET.SubElement(link, tag, name=f"{name}_{tag}_{index}")
                if shape[0] == "cylinder":
                    _, radius, length, xyz, rpy = shape
                    geometry = ("cylinder", {"radius": f"{radius:.12g}", "length": f"{length:.12g}"})
                elif shape[0] == "sphere":
                    _, radius, xyz, rpy = shape
                    geometry = ("sphere", {"radius": f"{radius:.12g}"})
                else:
                    _, size, xyz, rpy = shape
                    geometry = ("box", {"size": fmt(size)})
                ET.SubElement(el, "origin", xyz=fmt(xyz), rpy=fmt(rpy))
                ET.SubElement(ET.SubElement(el, "geometry"), geometry[0], **geometry[1])
                if tag == "collision" and grip_surface:
                    add_grip_contact_properties(el)
                if tag == "visual":
                    material = ET.SubElement(el, "material", name=f"{name}_color_{index}")
                    ET.SubElement(material, "color", rgba=color)
        if collide and shapes:
            self.self_collision_members.append(name)

    def joint(self, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limit=None,
              damping=None, mimic=None) -> None:
        joint = ET.SubElement(self.robot, "joint", name=name, type=kind)
        ET.SubElement(joint, "origin", xyz=fmt(xyz), rpy=fmt(rpy))
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=child)
        if axis is not None:
            ET.SubElement(joint, "axis", xyz=fmt(axis))
        if limit is not None:
            lower, upper, velocity, effort = limit
            ET.SubElement(joint, "limit", lower=f"{lower:.12g}", upper=f"{upper:.12g}",
                          velocity=f"{velocity:.12g}", effort=f"{effort:.12g}")
        if damping is not None:
            ET.SubElement(joint, "dynamics", damping=f"{damping:.12g}", friction="0")
        if mimic is not None:
            ET.SubElement(joint, "mimic", joint=mimic[0], multiplier=f"{mimic[1]:.12g}", offset="0")

    def actuator(self, joint: str) -> None:
        transmission = ET.SubElement(self.robot, "transmission", name=f"{joint}_transmission")
        ET.SubElement(transmission, "type").text = "transmission_interface/SimpleTransmission"
        transmission_joint = ET.SubElement(transmission, "joint", name=joint)
        ET.SubElement(transmission_joint, "hardwareInterface").text = "EffortJointInterface"
        actuator = ET.SubElement(transmission, "actuator", name=f"{joint}_motor")
        ET.SubElement(actuator, "mechanicalReduction").text = "1"

    def filter_self_collisions(self) -> None:
        group = ET.SubElement(self.robot, "drake:collision_filter_group", name="baxter_self")
        for member in self.self_collision_members:
            ET.SubElement(group, "drake:member", link=member)
        ET.SubElement(group, "drake:ignored_collision_filter_group", name="baxter_self")

    def text(self) -> str:
        ET.indent(self.robot, space="  ")
        body = ET.tostring(self.robot, encoding="unicode")
        return ('<?xml version="1.0"?>\n<!-- Generated by generate_baxter_urdf.py from the Baxter facts table; '
                'do not edit by hand. -->\n' + body.replace("<robot ", '<robot xmlns:drake="http://drake.mit.edu" ', 1)
                + "\n")


def add_body(urdf: UrdfWriter) -> None:
    urdf.link("base")
    # [8] torso inertia; [9.5] coarse boxes for torso and pedestal in the torso frame (min/max corners).
    torso_boxes = [((-0.204, -0.336, -0.0615), (0.200, 0.336, 0.24)),
                   ((-0.219, -0.226, 0.24), (0.127, 0.226, 0.64)),
                   ((-0.154, -0.082, 0.64), (0.142, 0.082, 0.875))]
    urdf.link("torso", (35.336455, (0, 0, 0), (1.849155, -0.000354, -0.154188, 1.662671, 0.003292, 0.802239)),
              [box_between(lo, hi) for lo, hi in torso_boxes], color=BLACK)
    pedestal_boxes = [((-0.50, -0.41, -0.9242), (0.415, 0.41, -0.63)),
                      ((-0.19, -0.187, -0.23), (0.187, 0.187, -0.0575))]
    pedestal_column = ("cylinder", 0.10, 0.40, (-0.01, 0, -0.43), (0, 0, 0))
    urdf.link("pedestal", (60.86397744, (0, 0, 0),
                           (5.0635929, 0.00103417, 0.80199628, 6.08689388, 0.00105311, 4.96191932)),
              [box_between(lo, hi) for lo, hi in pedestal_boxes] + [pedestal_column],
              color=GREY)
    # [2] head on a fixed pan of 0; its volume is the two r = 0.22 spheres of the facts [9.1].
    urdf.link("head", (0.547767, (0, 0, 0), (0.004641, 0.000159, 0.000242, 0.003295, -0.001324, 0.003415)),
              [("sphere", 0.075, (0, 0, -0.014), (0, 0, 0))], color=BLACK, collide=False)
    urdf.joint("torso_t0", "fixed", "base", "torso")
    urdf.joint("pedestal_fixed", "fixed", "torso", "pedestal")
    urdf.joint("head_pan", "fixed", "torso", "head", xyz=(0.06, 0, 0.686))


def box_between(lo, hi) -> tuple:
    size = tuple(h - low for low, h in zip(lo, hi, strict=True))
    center = tuple(0.5 * (low + h) for low, h in zip(lo, hi, strict=True))
    return ("box", size, center, (0, 0, 0))


def add_arm(urdf: UrdfWriter, side: str) -> None:
    mount_xyz, mount_rpy = ARM_MOUNTS[side]
    urdf.link(f"{side}_arm_mount")
    urdf.joint(f"{side}_torso_arm_mount", "fixed", "torso", f"{side}_arm_mount", mount_xyz, mount_rpy)
    for short, parent, child, xyz, rpy, lower, upper, velocity, effort in ARM_JOINTS:
        urdf.link(f"{side}_{child}", ARM_INERTIALS[child], ARM_SHAPES[child], ARM_COLORS[child])
        urdf.joint(f"{side}_{short}", "revolute", f"{side}_{parent}", f"{side}_{child}", xyz, rpy, axis=(0, 0, 1),
                   limit=(lower, upper, velocity, effort), damping=ARM_DAMPING)
        urdf.actuator(f"{side}_{short}")
    urdf.link(f"{side}_hand", ARM_INERTIALS["hand"], ARM_SHAPES["hand"], ARM_COLORS["hand"])
    urdf.joint(f"{side}_hand", "fixed", f"{side}_wrist", f"{side}_hand", (0, 0, 0.11355))
    urdf.link(f"{side}_hand_camera")
    urdf.joint(f"{side}_hand_camera", "fixed", f"{side}_hand", f"{side}_hand_camera", *HAND_CAMERA)


def add_right_gripper(urdf: UrdfWriter) -> None:
    urdf.link("right_gripper_base", (0.3, GRIPPER_BASE_CENTER, solid_box_inertia(0.3, GRIPPER_BASE_SIZE)),
              [("box", GRIPPER_BASE_SIZE, GRIPPER_BASE_CENTER, (0, 0, 0))], color=BLACK)
    urdf.joint("right_gripper_base", "fixed", "right_hand", "right_gripper_base", GRIPPER_BASE_XYZ)
    # The l finger's joint sits at y = -0.011 and its pad at +0.01725 from it, so the pads meet at q = 0 and
    # part as q_l grows; the r finger mirrors it (mimic, multiplier -1) [7.1, 7.3].
    for finger, slot_y, reflect in (("l", -FINGER_SLOT_Y, 1.0), ("r", FINGER_SLOT_Y, -1.0)):
        name = f"r_gripper_{finger}_finger"
        pad_xyz = (0, reflect * FINGER_WIDTH, 0.04)
        knuckle_xyz = (-reflect * 0.005, -reflect * 0.003, 0.0083)
        urdf.link(name, (0.02, pad_xyz, solid_box_inertia(0.02, FINGER_KNUCKLE_SIZE[:2] + (FINGER_LENGTH,))),
                  [("box", FINGER_PAD_SIZE, pad_xyz, (0, 0, 0)), ("box", FINGER_KNUCKLE_SIZE, knuckle_xyz, (0, 0, 0))],
                  color=GREY, grip_surface=True)
        limit = (0.0, FINGER_STROKE) if reflect > 0 else (-FINGER_STROKE, 0.0)
        urdf.joint(f"{name}_joint", "prismatic", "right_gripper_base", name, (0, slot_y, 0.02), axis=(0, 1, 0),
                   limit=limit + (FINGER_VELOCITY, FINGER_EFFORT), damping=FINGER_DAMPING,
                   mimic=None if reflect > 0 else ("r_gripper_l_finger_joint", -1.0))
        urdf.actuator(f"{name}_joint")
        tip = f"r_gripper_{finger}_finger_tip"
        tip_box_xyz = (0, -reflect * 0.0045, -0.015)
        urdf.link(tip, (0.01, tip_box_xyz, solid_box_inertia(0.01, TIP_SIZE)),
                  [("box", TIP_SIZE, tip_box_xyz, (0, 0, 0))], color=BLACK, grip_surface=True)
        urdf.joint(f"{tip}_joint", "fixed", name, tip, (0, reflect * FINGER_WIDTH, FINGER_LENGTH))
    urdf.link("right_gripper")
    urdf.joint("right_endpoint", "fixed", "right_gripper_base", "right_gripper", (0, 0, ENDPOINT_Z))


def baxter_urdf() -> str:
    urdf = UrdfWriter("baxter")
    add_body(urdf)
    add_arm(urdf, "right")
    add_arm(urdf, "left")
    add_right_gripper(urdf)
    urdf.filter_self_collisions()
    return urdf.text()


URDF_PATH = Path(__file__).with_name("baxter.urdf")

if __name__ == "__main__":
    URDF_PATH.write_text(baxter_urdf())
    sys.stdout.write(f"wrote {URDF_PATH}\n")
