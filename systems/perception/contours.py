"""Algorithm 1, steps 1 to 4: Gaussian smoothing, Canny edges, the contours of the edge map; and the silhouettes
of the objects among them.

A contour at even depth of the contour tree outlines a connected set of edges: an object's silhouette, when the
object stands alone. A contour at odd depth bounds a region between edges: a face of an object, the floor seen
through the tube, or the table around the objects.

An object at the table's edge has its outline joined to the table's edge, which runs out of the image: the
contour around both touches the image's border and outlines no object. Such a contour is taken apart (`bays`):
its thin parts (edges, no wider than the edge map's lines) are dropped and what stays of its regions, each with
the edges around it, is a silhouette of its own if it lies at the table's edge. (Elsewhere, what is joined to a
contour on the image's border is hidden in part by what runs out of view, the arm or the fingers.)
"""

import functools
import itertools
from dataclasses import dataclass

import cv2
import numpy as np

# The Canny thresholds are grey levels of the smoothed image (L1 Sobel gradient); they are what makes the
# detector fail in low light, as the paper's does.
GAUSSIAN_KERNEL = (5, 5)
CANNY_LOW, CANNY_HIGH = 12, 36
MIN_CONTOUR_PIXELS = 40.0  # smaller contours are noise
# A contour joined to the table's edge keeps only its parts wider than the edge map's lines (three pixels, five
# where two meet), within this margin (pixels) of its regions.
THIN = 7
BAY_MARGIN = 12


@dataclass(frozen=True)
class Contours:
    """The contours of an edge map, with their hierarchy: `parent[i]` is the index of the contour that encloses
    contour i (-1 for none)."""

    points: tuple[np.ndarray, ...]
    parent: np.ndarray
    depth: np.ndarray
    areas: np.ndarray  # of the polygons of the points, in pixels

    def is_hole(self, i: int) -> bool:
        return bool(self.depth[i] % 2)

    def children(self, i: int) -> list[int]:
        return [int(k) for k in np.flatnonzero(self.parent == i)]

    def descendants(self, i: int) -> list[int]:
        found, frontier = [], [i]
        while frontier:
            found += (children := [k for j in frontier for k in self.children(j)])
            frontier = children
        return found

    def ancestors(self, i: int) -> list[int]:
        found = []
        k = int(self.parent[i])
        while k >= 0:
            found.append(k)
            k = int(self.parent[k])
        return found

    def area(self, i: int) -> float:
        return float(self.areas[i])

    def boundary(self, i: int) -> np.ndarray:
        """The boundary of what contour i encloses (`boundaries`)."""
        return boundaries([self.points[i]], [self.is_hole(i)])[0]


def boundaries(contours: list[np.ndarray], holes: list[bool]) -> list[np.ndarray]:
    """The boundaries of what contours enclose (`holes`: whether each is a region's, else an edge set's), through
    the middle of the three-pixel edges, where Canny put them, as polygons (float pixel indices): a silhouette's
    outline is one pixel outside that, a region's one pixel inside. Each contour is simplified to within half a
    pixel, and each of its sides moved back across the edge by what dilating it by the 3 x 3 square moved it:
    |n_x| + |n_y| pixels along its normal n (`moved_sides`, for all the polygons at once)."""
    polygons = [cv2.approxPolyDP(points.reshape(-1, 1, 2), 0.5, True).reshape(-1, 2) for points in contours]
    found = [polygon.astype(float) for polygon in polygons]
    moving = [k for k, polygon in enumerate(polygons) if len(polygon) >= 3]
    if moving:
        for k, moved in zip(moving, moved_sides([polygons[k] for k in moving], [holes[k] for k in moving]),
                            strict=True):
            found[k] = moved
    return found


def moved_sides(polygons: list[np.ndarray], outwards: list[bool]) -> list[np.ndarray]:
    """Polygons with each side moved inwards (or, where `outwards`, outwards) by |n_x| + |n_y| pixels along its
    normal n: the vertices where the moved sides meet. All at once, one after the other (numpy's calls, not its
    arithmetic, are what costs here); points are complex numbers here: i d is d turned a quarter turn left."""
    lengths = [len(polygon) for polygon in polygons]
    offsets = [0, *itertools.accumulate(lengths)]
    p = np.concatenate(polygons).astype(float).view(complex).ravel()
    starts = np.array(offsets[:-1])
    of_polygon = np.repeat(np.arange(len(polygons)), lengths)
    first, count = starts[of_polygon], np.array(lengths)[of_polygon]
    along = np.arange(len(p)) - first
    after, previous = first + (along + 1) % count, first + (along - 1) % count
    directions = p[after] - p
    directions /= np.abs(directions)
    # The normal to the left of each side points inwards when its polygon runs counter-clockwise (area > 0).
    area = np.add.reduceat((p.conj() * p[after]).imag, starts)
    normals = directions * np.where((area > 0) != np.array(outwards), 1j, -1j)[of_polygon]
    moved = p + normals * (np.abs(normals.real) + np.abs(normals.imag))
    # Vertex k, where moved side k - 1 meets moved side k (where they are parallel, where side k starts).
    before, u = moved[previous], directions[previous]
    cross = (u.conj() * directions).imag
    meet = np.abs(cross) > 1e-6
    t = ((moved - before).conj() * directions).imag / np.where(meet, cross, 1.0)
    vertices = np.where(meet, before + t * u, moved).view(float).reshape(-1, 2)
    return [vertices[start:stop] for start, stop in itertools.pairwise(offsets)]


def grey_of(pixels: np.ndarray) -> np.ndarray:
    """The grey image of RGB or RGBA pixels."""
    if pixels.shape[2] == 4 and pixels.flags.c_contiguous:
        return cv2.cvtColor(pixels, cv2.COLOR_RGBA2GRAY)
    return cv2.cvtColor(np.ascontiguousarray(pixels[:, :, :3]), cv2.COLOR_RGB2GRAY)


def edge_map(grey: np.ndarray) -> np.ndarray:
    """Gaussian smoothing and Canny edges, thickened to three pixels: a closing bridges short gaps along an edge
    and the dilation those where edges meet at a corner, so that every face is a region of its own."""
    edges = cv2.Canny(cv2.GaussianBlur(grey, GAUSSIAN_KERNEL, 0), CANNY_LOW, CANNY_HIGH)
    edges = cv2.morphologyEx(edges, cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8))
    return cv2.dilate(edges, np.ones((3, 3), np.uint8))


class Pixels:
    """One image's RGB or RGBA pixels, and its grey levels and edge map (`edge_map`), each found once, when first
    needed, for every search in the image (the wrist camera's objects and its held handle)."""

    def __init__(self, rgb: np.ndarray):
        self.rgb = rgb

    @functools.cached_property
    def grey(self) -> np.ndarray:
        return grey_of(self.rgb)

    @functools.cached_property
    def edges(self) -> np.ndarray:
        return edge_map(self.grey)


def pixels_of(image: np.ndarray | Pixels) -> Pixels:
    """The Pixels of an image given as its RGB(A) pixels or as Pixels."""
    return image if isinstance(image, Pixels) else Pixels(image)


def find_contours(edges: np.ndarray, offset=(0, 0)) -> Contours:
    points, hierarchy = cv2.findContours(edges, cv2.RETR_TREE, cv2.CHAIN_APPROX_NONE, offset=offset)
    if hierarchy is None:
        return Contours((), np.zeros(0, int), np.zeros(0, int), np.zeros(0))
    parent = hierarchy[0][:, 3].astype(int)
    depth = np.zeros(len(points), int)
    for i in range(len(points)):
        k = parent[i]
        while k >= 0:
            depth[i] += 1
            k = parent[k]
    return Contours(tuple(p.reshape(-1, 2) for p in points), parent, depth,
                    np.array([cv2.contourArea(p) for p in points]))


def touches_border(points: np.ndarray, width: int, height: int, margin: int = 1) -> bool:
    """A contour on the image's border (within `margin` pixels: findContours leaves the outermost pixels out)
    belongs to something only partly in view."""
    x, y, w, h = cv2.boundingRect(points)
    return x <= margin or y <= margin or x + w >= width - margin or y + h >= height - margin


@dataclass(frozen=True)
class Silhouette:
    """Contour `index` of `contours`: the outline of one object, its faces among its descendants."""

    contours: Contours
    index: int

    @property
    def points(self) -> np.ndarray:
        return self.contours.points[self.index]

    def faces(self, min_area: float = MIN_CONTOUR_PIXELS) -> list[int]:
        """The regions inside the silhouette (its descendants at odd depth), largest first."""
        faces = [k for k in self.contours.descendants(self.index)
                 if self.contours.is_hole(k) and self.contours.area(k) >= min_area]
        return sorted(faces, key=self.contours.area, reverse=True)


def silhouettes(contours: Contours, edges: np.ndarray, table_edge=None) -> list[Silhouette]:
    """Every object's silhouette that lies wholly in the image: the outlines of connected edge sets that keep off
    the image's border, and the bays of those on it that lie at the table's edge (the module's doc).
    `table_edge()` draws the table's edge in the image, as a mask of the pixels near it (None: no bays)."""
    height, width = edges.shape
    found, edge_mask = [], None
    for i, points in enumerate(contours.points):
        if contours.is_hole(i) or contours.area(i) < MIN_CONTOUR_PIXELS:
            continue
        if not touches_border(points, width, height):
            found.append(Silhouette(contours, i))
            continue
        regions = [k for k in contours.children(i) if contours.area(k) >= MIN_CONTOUR_PIXELS]
        if regions and table_edge is not None:
            edge_mask = table_edge() if edge_mask is None else edge_mask
            found += [bay for bay in bays(contours, i, regions, edges)
                      if edge_mask[bay.points[:, 1], bay.points[:, 0]].any()]
    return found


def bays(contours: Contours, i: int, regions: list[int], edges: np.ndarray) -> list[Silhouette]:
    """The silhouettes of the objects joined to contour i (which touches the image's border) around its
    `regions`: the edges of the region's neighbourhood where the contour is thicker than a line."""
    height, width = edges.shape
    x0, y0 = np.min([contours.points[k].min(axis=0) for k in regions], axis=0) - BAY_MARGIN
    x1, y1 = np.max([contours.points[k].max(axis=0) for k in regions], axis=0) + BAY_MARGIN + 1
    x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, width), min(y1, height)
    filled = np.zeros((y1 - y0, x1 - x0), np.uint8)
    cv2.drawContours(filled, [contours.points[i]], -1, 1, thickness=cv2.FILLED, offset=(-x0, -y0))
    thick = cv2.morphologyEx(filled, cv2.MORPH_OPEN, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (THIN, THIN)))
    part = cv2.bitwise_and(edges[y0:y1, x0:x1], edges[y0:y1, x0:x1], mask=thick)
    pieces = find_contours(part, offset=(x0, y0))
    return [Silhouette(pieces, k) for k, points in enumerate(pieces.points)
            if not pieces.is_hole(k) and pieces.area(k) >= MIN_CONTOUR_PIXELS
            and not touches_border(points, width, height)]
