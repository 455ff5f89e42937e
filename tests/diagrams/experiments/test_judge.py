"""The judge reads the cube against the tube's mouth in the tube's own frame, at any yaw; or, in the reach task,
the cube's centre against the zone's rectangle; and a fixture (the tube, the wall) moved too far is a failure."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from diagrams.experiments.judge import FIXTURE_MOVE_LIMIT, Judge, judge_reach, judge_tube
from diagrams.scenario import MODELS_DIR, Zone
from diagrams.scenario_loading import LoadScenario


def tube_at(x, y, yaw_deg):
    return RigidTransform(RotationMatrix.MakeZRotation(np.radians(yaw_deg)), [x, y, -0.18])


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, -45.0, 90.0, 180.0])
def test_the_cube_is_out_when_it_is_in_front_of_the_mouth_along_the_tubes_axis(yaw_deg):
    X_WTube = tube_at(0.6, -0.12, yaw_deg)
    for depth, out in ((-0.03, True), (0.03, False), (0.20, False)):
        # On the tube's axis, `depth` from the mouth into the tube (negative: in front of the mouth), and off it.
        for across in (0.0, 0.2):
            p_WCube = X_WTube @ np.array([depth, across, 0.03])
            verdict = judge_tube(p_WCube, X_WTube, X_WTube)
            assert verdict.success == out and verdict.moved == 0.0, (yaw_deg, depth, across)
            assert verdict.reason == ("the cube left the tube" if out
                                      else "the plan completed but the cube is still in the tube")


def test_a_cube_beside_a_turned_tube_is_not_out_by_its_world_x():
    # The tube turned a quarter: its mouth faces -y. A cube at a smaller x than the mouth but behind it along the
    # axis is still in.
    X_WTube = tube_at(0.6, -0.12, 90.0)
    p_WCube = X_WTube @ np.array([0.10, 0.02, 0.03])
    assert p_WCube[0] < 0.6
    assert judge_tube(p_WCube, X_WTube, X_WTube).success is False


def test_a_dragged_tube_is_a_failure():
    start = tube_at(0.6, -0.12, 20.0)
    end = tube_at(0.6 + FIXTURE_MOVE_LIMIT, -0.12, 20.0)
    verdict = judge_tube(end @ np.array([-0.05, 0.0, 0.03]), start, end)
    assert not verdict.success and verdict.moved == pytest.approx(FIXTURE_MOVE_LIMIT)
    assert verdict.reason == "the tube was dragged"


@pytest.mark.parametrize("yaw_deg", [0.0, 15.0, -70.0, 180.0])
def test_the_cube_is_within_reach_when_its_centre_is_inside_the_zones_rectangle(yaw_deg):
    zone = Zone(x=0.7, y=-0.1, yaw_deg=yaw_deg, length=0.14, width=0.20)
    X_WZone = tube_at(zone.x, zone.y, yaw_deg)
    wall = tube_at(0.9, 0.0, yaw_deg)
    # In the zone's frame: inside, just inside a corner, and beyond each edge.
    for (x, y), inside in (((0.0, 0.0), True), ((0.069, -0.099), True), ((0.071, 0.0), False),
                           ((-0.071, 0.0), False), ((0.0, 0.101), False), ((0.0, -0.101), False)):
        verdict = judge_reach(zone, X_WZone @ np.array([x, y, 0.025]), wall, wall)
        assert verdict.success == inside, (yaw_deg, x, y)
        assert verdict.reason == "the cube is within reach" if inside else "not within reach" in verdict.reason


def test_a_moved_wall_is_a_failure_and_the_judge_reads_the_tasks_fixture():
    zone = Zone()
    start, end = tube_at(0.9, 0.0, 15.0), tube_at(0.9, FIXTURE_MOVE_LIMIT, 15.0)
    verdict = judge_reach(zone, [zone.x, zone.y, -0.15], start, end)
    assert not verdict.success and verdict.reason == "the wall was moved"
    reach, tube = (LoadScenario(MODELS_DIR / "scenarios" / name) for name in ("reach.yaml", "default.yaml"))
    assert Judge(reach).fixture == "wall" and Judge(tube).fixture == "tube"
    in_zone, before_mouth = [reach.zone.x, reach.zone.y, -0.15], start @ np.array([-0.05, 0.0, 0.03])
    assert Judge(reach)(in_zone, start, start).success and not Judge(reach)(before_mouth, start, start).success
    assert Judge(tube)(before_mouth, start, start).success
