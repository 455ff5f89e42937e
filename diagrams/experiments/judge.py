"""Physics decides: the outcome of a trial, read from the plant's poses alone, by the scenario's task.

`Judge(scenario)` names the task's fixture, the body the cube lies against that must stay where it is (the tube,
or the reach task's wall), and judges the cube's centre and the fixture's poses at the start and the end:
- tube: the cube's centre in front of the tube's mouth, in the tube's own frame (at the middle of its mouth, +x
  along its axis into it: the cube is out when its x there is negative);
- reach: the cube's centre inside the zone's rectangle (the zone is drawn on the table, where the scenario puts
  it);
and in both the fixture moved less than FIXTURE_MOVE_LIMIT in the table plane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from diagrams.scenario import Scenario
from diagrams.scene_geometry import zone_extent, zone_pose
from diagrams.station import fixture_name

FIXTURE_MOVE_LIMIT = 0.02  # metres the tube or the wall may be moved in the table plane


@dataclass(frozen=True)
class Verdict:
    """Whether the trial succeeded, how far the fixture moved (m, in the table plane), and why, in words: what
    succeeded, or why a completed plan did not."""

    success: bool
    moved: float
    reason: str


def moved(X_start: RigidTransform, X_end: RigidTransform) -> float:
    return float(np.linalg.norm(X_end.translation()[:2] - X_start.translation()[:2]))


def judge_tube(p_WCube: np.ndarray, X_WTube_start: RigidTransform, X_WTube_end: RigidTransform) -> Verdict:
    drag = moved(X_WTube_start, X_WTube_end)
    p_TubeCube = X_WTube_end.inverse() @ np.asarray(p_WCube, float)
    if p_TubeCube[0] < 0.0 and drag < FIXTURE_MOVE_LIMIT:
        return Verdict(True, drag, "the cube left the tube")
    return Verdict(False, drag, "the tube was dragged" if drag >= FIXTURE_MOVE_LIMIT
                   else "the plan completed but the cube is still in the tube")


def judge_reach(zone, p_WCube: np.ndarray, X_WWall_start: RigidTransform, X_WWall_end: RigidTransform) -> Verdict:
    shift = moved(X_WWall_start, X_WWall_end)
    x, y = zone_pose(zone).inverse().apply(np.asarray(p_WCube, float)[:2]).tolist()
    x_min, y_min, x_max, y_max = zone_extent(zone)
    if x_min <= x <= x_max and y_min <= y <= y_max and shift < FIXTURE_MOVE_LIMIT:
        return Verdict(True, shift, "the cube is within reach")
    return Verdict(False, shift, "the wall was moved" if shift >= FIXTURE_MOVE_LIMIT
                   else f"the plan completed but the cube is not within reach ({_outside(x, y, zone):.3f} m out of "
                        f"the zone)")


def _outside(x: float, y: float, zone) -> float:
    """How far a point of the zone's frame lies outside its rectangle."""
    x_min, y_min, x_max, y_max = zone_extent(zone)
    return math.hypot(max(x_min - x, 0.0, x - x_max), max(y_min - y, 0.0, y - y_max))


class Judge:
    """Physics' verdict on a trial of the scenario's task (the module's doc); `fixture` is the body to read the
    start and end poses of."""

    def __init__(self, scenario: Scenario):
        self.fixture = fixture_name(scenario)
        self._zone = scenario.zone

    def __call__(self, p_WCube: np.ndarray, X_WFixture_start: RigidTransform,
                 X_WFixture_end: RigidTransform) -> Verdict:
        if self._zone is not None:
            return judge_reach(self._zone, p_WCube, X_WFixture_start, X_WFixture_end)
        return judge_tube(p_WCube, X_WFixture_start, X_WFixture_end)
