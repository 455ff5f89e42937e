"""A designed tool written out: the tool-set YAML the scenarios read, a watertight STL ready to print (millimetres,
the union of the same boxes the simulation builds the tool from), and a picture of the design."""

from pathlib import Path

import matplotlib
import trimesh
from pydrake.common.yaml import yaml_dump_typed

from diagrams.scenario import ToolSet, ToolShape
from diagrams.scene_geometry import tool_parts
from systems.messages import Term
from systems.tool_geometry import GRASP_OFFSET

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.patches import Rectangle  # noqa: E402

MM = 1000.0


def write_tool_set(path: Path, name: str, shape: ToolShape, comment: str) -> None:
    """A tool-set file (models/tools/*.yaml) holding the one tool `name`."""
    path.write_text(f"# {comment}\n# Lengths in metres, as in models/tools/*.yaml.\n"
                    + yaml_dump_typed(ToolSet({name: shape})))


def tool_mesh(shape: ToolShape) -> trimesh.Trimesh:
    """The tool as one solid in millimetres: its base on z = 0, its handle's centre at the origin, x along the
    handle to its back end (the tool's frame T)."""
    boxes = [trimesh.creation.box(bounds=[[x0 * MM, y0 * MM, 0.0], [x1 * MM, y1 * MM, shape.thickness * MM]])
             for _, (x0, y0, x1, y1) in tool_parts(shape)]
    return trimesh.boolean.union(boxes, engine="manifold") if len(boxes) > 1 else boxes[0]


def write_stl(path: Path, shape: ToolShape) -> None:
    mesh = tool_mesh(shape)
    if not (mesh.is_watertight and mesh.is_winding_consistent):
        raise ValueError(f"the mesh of {shape} is not a closed solid")
    mesh.export(path, file_type="stl")


def plot_design(path: Path, tool, scene: Term) -> None:
    """Two top views, the robot below them: the tool with its dimensions in millimetres, and the tool where the
    design places it in the tube as perception measured it (x into the tube drawn up, the robot's left left)."""
    shape = tool.shape()
    parts = tool_parts(shape)
    figure, (alone, placed) = plt.subplots(1, 2, figsize=(10, 6), width_ratios=[1, 1])
    # In both views a point (x, y) of a frame with x up and y to the left is drawn at (-y, x).
    for _, (x0, y0, x1, y1) in parts:
        alone.add_patch(Rectangle((-y1 * MM, x0 * MM), (y1 - y0) * MM, (x1 - x0) * MM, color="tab:orange"))
    half_l, half_w = shape.handle_length / 2 * MM, shape.handle_width / 2 * MM
    hook = parts[1][1]
    side = 1 if tool.hook_side == "left" else -1  # the hook is drawn towards -side, the robot's left being left
    far = side * (half_w + 8)  # the handle's dimension on the side away from the hook
    _dimension(alone, (far, -half_l), (far, half_l), f"{shape.handle_length * MM:.1f}", vertical=True)
    _dimension(alone, (-half_w, -half_l - 8), (half_w, -half_l - 8), f"{shape.handle_width * MM:.1f}")
    _dimension(alone, (-hook[3] * MM, half_l + 8), (-hook[1] * MM, half_l + 8), f"{tool.hook_length * MM:.1f}")
    tip = -side * (half_w + tool.hook_length * MM) - side * 8
    _dimension(alone, (tip, hook[0] * MM), (tip, hook[2] * MM), f"{tool.hook_width * MM:.1f}", vertical=True)
    grasp = -half_l + GRASP_OFFSET * MM
    alone.plot([0.0], [grasp], "k+", ms=10)
    alone.text(-side * (half_w + 4), grasp, "grasp", fontsize=8, ha="left" if side < 0 else "right", va="center")
    alone.set_title(f"designed tool, {shape.thickness * MM:.0f} mm thick, {shape.mass * 1000:.0f} g of PLA\n"
                    f"dimensions in mm; back end up, robot below", fontsize=9)
    _frame(alone, [(-half_w - tool.hook_length * MM - 30, half_w + tool.hook_length * MM + 30),
                   (-half_l - 25, half_l + 25)])

    length, width, cube, cube_side, depth = scene.args
    walls = 12.0
    for y0, y1 in ((width / 2 * MM, width / 2 * MM + walls), (-width / 2 * MM - walls, -width / 2 * MM)):
        placed.add_patch(Rectangle((-y1, 0.0), y1 - y0, length * MM + walls, color="tab:blue"))
    placed.add_patch(Rectangle((-width / 2 * MM - walls, length * MM), width * MM + 2 * walls, walls,
                               color="tab:blue"))
    cy0 = width / 2 - cube if cube_side == "left" else -width / 2
    placed.add_patch(Rectangle((-(cy0 + cube) * MM, depth * MM), cube * MM, cube * MM, color="tab:red"))
    px, py = tool.placement
    for _, (x0, y0, x1, y1) in parts:
        placed.add_patch(Rectangle((-(py + y1) * MM, (px + x0) * MM), (y1 - y0) * MM, (x1 - x0) * MM,
                                   color="tab:orange", alpha=0.85))
    placed.plot([-py * MM], [(px - shape.handle_length / 2 + GRASP_OFFSET) * MM], "k+", ms=10)
    placed.axhline(0.0, color="grey", lw=0.8, ls="--")
    placed.text(width / 2 * MM + walls + 4, 2, "mouth", fontsize=8, color="grey")
    assumed = "; ".join(tool.assumptions) or "none"
    placed.set_title(f"in the tube as perceived ({length * MM:.0f} x {width * MM:.0f} mm, cube {cube_side}, "
                     f"{depth * MM:.0f} mm deep)\nassumed, never tested: {assumed}", fontsize=9, wrap=True)
    _frame(placed, [(-width / 2 * MM - 40, width / 2 * MM + 40),
                    ((px - shape.handle_length / 2) * MM - 20, length * MM + 30)])
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def _dimension(axes, start, end, label: str, vertical: bool = False) -> None:
    axes.annotate("", xy=end, xytext=start, arrowprops={"arrowstyle": "<->", "lw": 0.8})
    middle = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)
    axes.text(*middle, label, fontsize=8, ha="center", va="center", rotation=90 if vertical else 0,
              bbox={"fc": "white", "ec": "none", "pad": 0.5})


def _frame(axes, limits) -> None:
    (x0, x1), (y0, y1) = limits
    axes.set_xlim(x0, x1)
    axes.set_ylim(y0, y1)
    axes.set_aspect("equal")
    axes.set_xlabel("-y (mm): the robot's left is left")
    axes.set_ylabel("x (mm)")
    axes.grid(alpha=0.2)
    axes.tick_params(labelsize=7)
