"""Physics decides: the outcome of a trial, read from the plant's poses alone."""

import numpy as np
from pydrake.math import RigidTransform

TUBE_DRAG_LIMIT = 0.02  # metres the tube may be dragged in the table plane


def judge(p_WCube: np.ndarray, X_WTube_start: RigidTransform, X_WTube_end: RigidTransform) -> tuple[bool, float]:
    """Whether the cube's centre is in front of the tube's mouth, in the tube's own frame (at the middle of its
    mouth, +x along its axis into it: the cube is out when its x there is negative), and the tube moved less than
    TUBE_DRAG_LIMIT; and how far the tube moved."""
    drag = float(np.linalg.norm(X_WTube_end.translation()[:2] - X_WTube_start.translation()[:2]))
    p_TubeCube = X_WTube_end.inverse() @ np.asarray(p_WCube, float)
    return bool(p_TubeCube[0] < 0.0 and drag < TUBE_DRAG_LIMIT), drag
