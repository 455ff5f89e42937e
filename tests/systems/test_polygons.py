"""Distances between convex polygons: zero when they overlap or touch, the gap between them otherwise, whatever
their orientation."""

import math

import numpy as np
import pytest

from systems.polygons import convex_distance


def square(x: float, y: float, yaw: float = 0.0, half: float = 0.5) -> np.ndarray:
    corners = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])
    c, s = math.cos(yaw), math.sin(yaw)
    return corners @ np.array([[c, s], [-s, c]]) + [x, y]


@pytest.mark.parametrize("b, distance", [
    (square(0.5, 0.5), 0.0),  # overlapping
    (square(1.0, 0.0), 0.0),  # sharing an edge
    (square(3.0, 0.0), 2.0),  # side by side
    (square(3.0, 4.0), math.hypot(2.0, 3.0)),  # corner to corner
    (square(2.0, 0.0, math.pi / 4), 1.5 - math.sqrt(0.5)),  # a turned square's corner to an edge
])
def test_the_distance_between_two_squares(b, distance):
    a = square(0.0, 0.0)
    assert convex_distance(a, b) == pytest.approx(distance, abs=1e-12)
    assert convex_distance(b, a) == pytest.approx(distance, abs=1e-12)
