"""Distances between convex polygons in the table plane: whether two footprints overlap, and how far apart they
are."""

import numpy as np


def convex_distance(a: np.ndarray, b: np.ndarray) -> float:
    """The distance between two convex polygons (N x 2 and M x 2 vertices, in order): 0 when they overlap."""
    if _separated(a, b) is None:
        return 0.0
    return min(min(_point_to_segments(p, b) for p in a), min(_point_to_segments(p, a) for p in b))


def _separated(a: np.ndarray, b: np.ndarray):
    """A separating axis of two convex polygons, or None if they overlap (the separating axis theorem)."""
    for polygon in (a, b):
        edges = np.roll(polygon, -1, axis=0) - polygon
        for normal in np.column_stack([edges[:, 1], -edges[:, 0]]):
            pa, pb = a @ normal, b @ normal
            if pa.max() <= pb.min() or pb.max() <= pa.min():
                return normal
    return None


def _point_to_segments(p: np.ndarray, polygon: np.ndarray) -> float:
    starts, ends = polygon, np.roll(polygon, -1, axis=0)
    d = ends - starts
    t = np.clip(np.sum((p - starts) * d, axis=1) / np.maximum(np.sum(d * d, axis=1), 1e-300), 0.0, 1.0)
    return float(np.min(np.linalg.norm(starts + t[:, None] * d - p, axis=1)))
