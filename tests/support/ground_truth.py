"""The boxes perception should report, from the plant's body poses and the scenario's known shapes (never shown
to the detector)."""

from systems.scene_geometry import tool_parts


def ground_truth(scenario, plant, plant_context) -> dict:
    """{"cube": box, "tube": box, "free_space": box, "tools": {name: {"box", "handle", "hooks"}}}; boxes are
    (x_min, y_min, x_max, y_max) in W and hooks a list of (end, side, box)."""
    def xy(name):
        return plant.GetBodyByName(name).EvalPoseInWorld(plant_context).translation()[:2]

    tube, half = scenario.tube, scenario.cube.size / 2
    cube_x, cube_y = xy("cube")
    cube = (cube_x - half, cube_y - half, cube_x + half, cube_y + half)
    tube_x, tube_y = xy("tube")  # the middle of the mouth
    wall = tube.inner_width / 2 + tube.wall_thickness
    # The free space is the inner floor between the walls (docs/conventions.md).
    free_space = (tube_x, tube_y - tube.inner_width / 2, tube_x + tube.inner_length, tube_y + tube.inner_width / 2)
    tools = {}
    for placement in scenario.tools:
        shape = scenario.shapes[placement.name]
        x, y = xy(placement.name)
        parts = {name: (b[0] + x, b[1] + y, b[2] + x, b[3] + y) for name, b in tool_parts(shape)}
        hooks = [(hook.end, side, parts[f"hook{k}_{side}"]) for k, hook in enumerate(shape.hooks)
                 for side in (("left", "right") if hook.side == "both" else (hook.side,))]
        boxes = list(parts.values())
        tools[placement.name] = {
            "box": (min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes),
                    max(b[3] for b in boxes)),
            "handle": parts["handle"], "hooks": hooks}
    return {"cube": cube, "tube": (tube_x, tube_y - wall, tube_x + tube.inner_length + tube.wall_thickness,
                                   tube_y + wall),
            "free_space": free_space, "tools": tools}

