"""Accuracy of perception against the plant's ground truth, over random placements of the cube, the tube and
both tool sets: every object found and classified right, each hook's end and side right, every corner of every
box (objects, handles, hooks, the tube's free space) within 5 mm, from the global camera."""

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from diagrams.experiments.randomize import randomized_scenario
from diagrams.scenario import MODELS_DIR, LoadScenario, ToolPlacement, ToolSet
from diagrams.station import MakeStation
from diagrams.tool_use import MakeObjectDetector

PLACEMENTS_PER_SET = 50
TOOL_SETS = ("wide_hooks", "narrow_hooks")
MAX_CORNER_ERROR = 0.005


def scenario_with_tool_set(tool_set: str):
    """The default scenario with every tool of one tool set on the table."""
    path = MODELS_DIR / "tools" / f"{tool_set}.yaml"
    shapes = sorted(yaml_load_typed(filename=str(path), schema=ToolSet).tools)
    tools = [ToolPlacement(name=f"tool_{chr(ord('a') + i)}", shape=shape, x=0.55, y=-0.30 - 0.14 * i)
             for i, shape in enumerate(shapes)]
    return LoadScenario(MODELS_DIR / "scenarios" / "default.yaml",
                         {"tool_sets": [str(path)], "tools": tools, "teacher_tool": ""})


def first_record(scenario):
    """The detector's record after its first look, and the plant's context it looked at."""
    station = MakeStation(scenario)
    detector = MakeObjectDetector(scenario)
    station_context = station.CreateDefaultContext()
    context = detector.CreateDefaultContext()
    for port in ("global_camera.rgb_image", "wrist_camera.rgb_image", "baxter.state"):
        detector.GetInputPort(port).FixValue(context, station.GetOutputPort(port).Eval(station_context))
    detector.ExecuteForcedEvents(context, publish=False)
    plant = station.GetSubsystemByName("plant")
    return detector.GetOutputPort("primitive_states").Eval(context), plant, plant.GetMyContextFromRoot(station_context)


def corner_error(detected, truth) -> float:
    return float(np.max(np.abs(np.array(detected.corners()) - np.array(truth))))


def compare(record, truth) -> tuple[list[str], list[float]]:
    """What is wrong with a record, and the corner errors of everything it got right."""
    problems, errors = [], []
    if not record.valid:
        return [f"invalid: {record.reason}"], errors
    kinds = [o.kind for o in record.objects]
    if kinds.count("cube") != 1 or kinds.count("tube") != 1 or kinds.count("tool") != len(truth["tools"]):
        problems.append(f"found {kinds}, expected a cube, a tube and {len(truth['tools'])} tools")
    for kind in ("cube", "tube"):
        if kind in kinds:
            errors.append(corner_error(record.by_id(kind).world_box(), truth[kind]))
    if "tube" in kinds:
        tube = record.by_id("tube")
        errors.append(corner_error(tube.part_in_world(tube.free_space), truth["free_space"]))
    for name, tool in truth["tools"].items():
        center = np.mean(np.reshape(tool["box"], (2, 2)), axis=0)
        found = [o for o in record.of_kind("tool") if np.linalg.norm(np.array(o.world_box().center) - center) < 0.03]
        if len(found) != 1:
            problems.append(f"{name}: {len(found)} detections near its centre {center.round(3).tolist()}")
            continue
        detected = found[0]
        hooks = sorted((h.end, h.side) for h in detected.hooks)
        if hooks != sorted((end, side) for end, side, _ in tool["hooks"]):
            problems.append(f"{name}: hooks {hooks}, expected {[(e, s) for e, s, _ in tool['hooks']]}")
            continue
        errors += [corner_error(detected.world_box(), tool["box"]),
                   corner_error(detected.part_in_world(detected.handle), tool["handle"])]
        by_place = {(h.end, h.side): detected.part_in_world(h.box) for h in detected.hooks}
        errors += [corner_error(by_place[(end, side)], box) for end, side, box in tool["hooks"]]
    return problems, errors


def test_global_camera_finds_every_object_within_5mm_over_100_random_placements(perception_ground_truth,
                                                                                record_property):
    problems, errors, worst = [], [], (0.0, None)
    for tool_set in TOOL_SETS:
        base = scenario_with_tool_set(tool_set)
        for seed in range(PLACEMENTS_PER_SET):
            scenario = randomized_scenario(base, seed)
            record, plant, plant_context = first_record(scenario)
            wrong, placement_errors = compare(record, perception_ground_truth(scenario, plant, plant_context))
            problems += [f"{tool_set} seed {seed}: {p}" for p in wrong]
            errors += placement_errors
            if placement_errors and max(placement_errors) > worst[0]:
                worst = (max(placement_errors), f"{tool_set} seed {seed}")
    mm = 1000 * np.array(errors)
    summary = (f"{2 * PLACEMENTS_PER_SET} placements, {len(mm)} boxes: corner error median {np.median(mm):.2f} mm, "
               f"p90 {np.percentile(mm, 90):.2f} mm, max {mm.max():.2f} mm ({worst[1]})")
    print(summary)
    record_property("corner_error", summary)
    assert not problems, "\n".join(problems)
    assert mm.max() <= 1000 * MAX_CORNER_ERROR, summary
