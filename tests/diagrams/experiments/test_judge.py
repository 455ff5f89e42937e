"""The judge reads the cube against the tube's mouth in the tube's own frame, at any yaw."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from diagrams.experiments.judge import TUBE_DRAG_LIMIT, judge


def tube_at(x, y, yaw_deg):
    return RigidTransform(RotationMatrix.MakeZRotation(np.radians(yaw_deg)), [x, y, -0.18])


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, -45.0, 90.0, 180.0])
def test_the_cube_is_out_when_it_is_in_front_of_the_mouth_along_the_tubes_axis(yaw_deg):
    X_WTube = tube_at(0.6, -0.12, yaw_deg)
    for depth, out in ((-0.03, True), (0.03, False), (0.20, False)):
        # On the tube's axis, `depth` from the mouth into the tube (negative: in front of the mouth), and off it.
        for across in (0.0, 0.2):
            p_WCube = X_WTube @ np.array([depth, across, 0.03])
            success, drag = judge(p_WCube, X_WTube, X_WTube)
            assert success == out and drag == 0.0, (yaw_deg, depth, across)


def test_a_cube_beside_a_turned_tube_is_not_out_by_its_world_x():
    # The tube turned a quarter: its mouth faces -y. A cube at a smaller x than the mouth but behind it along the
    # axis is still in.
    X_WTube = tube_at(0.6, -0.12, 90.0)
    p_WCube = X_WTube @ np.array([0.10, 0.02, 0.03])
    assert p_WCube[0] < 0.6
    assert judge(p_WCube, X_WTube, X_WTube)[0] is False


def test_a_dragged_tube_is_a_failure():
    start = tube_at(0.6, -0.12, 20.0)
    end = tube_at(0.6 + TUBE_DRAG_LIMIT, -0.12, 20.0)
    success, drag = judge(end @ np.array([-0.05, 0.0, 0.03]), start, end)
    assert not success and drag == pytest.approx(TUBE_DRAG_LIMIT)
