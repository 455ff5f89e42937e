"""Physics decides: the outcome of a trial, read from the plant's poses alone."""

import numpy as np

TUBE_DRAG_LIMIT = 0.02  # metres the tube may be dragged in the table plane


def judge(cube_end: np.ndarray, tube_start: np.ndarray, tube_end: np.ndarray) -> tuple[bool, float]:
    """Whether the cube's centre is in front of the tube's mouth (the tube's frame is at the middle of its mouth)
    and the tube moved less than TUBE_DRAG_LIMIT; and how far the tube moved."""
    drag = float(np.linalg.norm(tube_end[:2] - tube_start[:2]))
    return bool(cube_end[0] < tube_end[0] and drag < TUBE_DRAG_LIMIT), drag
