"""The scene's geometry as the systems and the builders both need it: the footprints of the tube and the tools,
the tube's inner floor and where the cube sits in it. Footprints are (x_min, y_min, x_max, y_max) in W.

The arguments are the scenario's plain records (diagrams/scenario.py: Tube, Cube, ToolShape, ToolPlacement) or
anything with the same fields; nothing here imports diagrams/.
"""

def tube_footprint(tube) -> tuple[float, float, float, float]:
    half = tube.inner_width / 2 + tube.wall_thickness
    return (tube.mouth_x, tube.center_y - half,
            tube.mouth_x + tube.inner_length + tube.wall_thickness, tube.center_y + half)


def tube_inner(tube) -> tuple[float, float, float, float]:
    half = tube.inner_width / 2
    return (tube.mouth_x, tube.center_y - half, tube.mouth_x + tube.inner_length, tube.center_y + half)


def cube_center(tube, cube) -> tuple[float, float]:
    """The cube's centre in the table plane, against the `side` inner wall at `depth` from the mouth."""
    x = tube.mouth_x + cube.depth + cube.size / 2
    offset = tube.inner_width / 2 - cube.size / 2
    return x, tube.center_y + (offset if cube.side == "left" else -offset)


def tool_parts(shape) -> list[tuple[str, tuple[float, float, float, float]]]:
    """The tool's boxes in its own frame T (handle centre at the origin, x along the handle): the handle,
    then one box per hook and side, as (name, (x_min, y_min, x_max, y_max))."""
    half_l, half_w = shape.handle_length / 2, shape.handle_width / 2
    parts = [("handle", (-half_l, -half_w, half_l, half_w))]
    for k, hook in enumerate(shape.hooks):
        if hook.end == "back":
            x0 = half_l - hook.width
        elif hook.end == "front":
            x0 = -half_l
        else:
            x0 = -hook.width / 2
        sides = ("left", "right") if hook.side == "both" else (hook.side,)
        for side in sides:
            y0, y1 = (half_w, half_w + hook.length) if side == "left" else (-half_w - hook.length, -half_w)
            parts.append((f"hook{k}_{side}", (x0, y0, x0 + hook.width, y1)))
    return parts


def tool_footprint(placement, shape) -> tuple[float, float, float, float]:
    boxes = [box for _, box in tool_parts(shape)]
    return (placement.x + min(b[0] for b in boxes), placement.y + min(b[1] for b in boxes),
            placement.x + max(b[2] for b in boxes), placement.y + max(b[3] for b in boxes))
