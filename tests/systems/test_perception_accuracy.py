"""Accuracy of perception against the plant's ground truth, over seeded random layouts with every object turned
(randomize.py: the tube within 45 degrees, the tools at any yaw) of both tool sets and of shapes no demonstration
has shown (models/tools/unseen.yaml), from the global camera: every object found and classified right, every
tool's frame that of its own shape (docs/conventions.md, "Tool frame": its back end the end its hooks name, at any
yaw), each hook's side, end and place along the handle right; the corners of every rectangle (objects, handles,
hooks, the tube's free space) and every yaw within the bounds below. One station per tool set, its bodies moved
in its context and rendered: no simulation."""

import math

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RigidTransform, RotationMatrix

from diagrams.experiments.randomize import randomized_scenario
from diagrams.scenario import MODELS_DIR, ToolPlacement, ToolSet
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import cube_pose, tool_pose, tube_pose
from diagrams.station import MakeStation
from diagrams.system_config import camera_model, global_camera_pose, scene_knowledge
from systems.messages import PrimitiveStates, box_corners, wrap_angle
from systems.perception.camera import checked_pixels
from systems.perception.detection import detect_objects
from systems.perception.record import turned, world_record
from systems.perception.shapes import hooked_end

LAYOUTS = {"wide_hooks": 70, "narrow_hooks": 70, "unseen": 70}
MEDIAN_CORNER_ERROR, MAX_CORNER_ERROR = 0.002, 0.005
MAX_YAW_ERROR = math.radians(1.5)
MAX_AT_ERROR = 0.005  # a hook's place along the handle
# A tool whose hooks name no end, lying this close to W's y, may be seen with either end as its back end in a first
# look (docs/conventions.md, "Tool frame").
ALONG_Y = math.radians(3.0)


def scenario_with_tool_set(tool_set: str):
    """The default scenario with every tool of one tool set on the table."""
    path = MODELS_DIR / "tools" / f"{tool_set}.yaml"
    shapes = sorted(yaml_load_typed(filename=str(path), schema=ToolSet).tools)
    # Where they lie does not matter (each layout moves them): in two columns, apart.
    tools = [ToolPlacement(name=f"tool_{chr(ord('a') + i)}", shape=shape, x=(0.45, 0.80)[i % 2],
                           y=(-0.31, -0.54, -0.80)[i // 2]) for i, shape in enumerate(shapes)]
    return LoadScenario(MODELS_DIR / "scenarios" / "default.yaml",
                        {"tool_sets": [str(path)], "tools": tools, "teacher_tool": ""})


class Layouts:
    """A station for a scenario, whose bodies are put where a random layout of it has them."""

    def __init__(self, scenario):
        self.scenario = scenario
        self.station = MakeStation(scenario)
        self.context = self.station.CreateDefaultContext()
        self.plant = self.station.GetSubsystemByName("plant")
        self.plant_context = self.plant.GetMyMutableContextFromRoot(self.context)
        self.camera, self.X_WC = camera_model(scenario.global_camera), global_camera_pose(scenario.global_camera)
        self.knowledge = scene_knowledge(scenario)

    def place(self, layout) -> None:
        top, tube, cube = layout.table.top_z, layout.tube, layout.cube
        poses = {"tube": (tube_pose(tube), top),
                 "cube": (cube_pose(tube, cube), top + tube.floor_thickness + cube.size / 2)}
        poses.update({p.name: (tool_pose(p), top) for p in layout.tools})
        for name, (pose, z) in poses.items():
            self.plant.SetFreeBodyPose(self.plant_context, self.plant.GetBodyByName(name), RigidTransform(
                RotationMatrix.MakeZRotation(pose.yaw), [pose.x, pose.y, z]))

    def record(self) -> PrimitiveStates:
        image = self.station.GetOutputPort("global_camera.rgb_image").Eval(self.context)
        view = detect_objects(checked_pixels(image, self.camera, "global_camera.rgb_image"), self.camera, self.X_WC,
                              self.knowledge)
        return world_record(PrimitiveStates(valid=False, reason="first look"), view, 0.0)


def corner_errors(detected, truth, box_d, box_t) -> list[float]:
    """The distances between the corners of a box of the detected object and the same box of the truth."""
    return np.linalg.norm(detected.pose.apply(box_corners(box_d)) - truth.pose.apply(box_corners(box_t)),
                          axis=1).tolist()


def cube_errors(detected, truth) -> list[float]:
    """A square's corners, each matched with the nearest (its frame is a quarter turn's choice)."""
    d, t = detected.corners(), truth.corners()
    return [float(np.min(np.linalg.norm(t - p, axis=1))) for p in d]


def compare(record, truth, figures) -> list[str]:
    """What is wrong with a record; its errors go into `figures` (corner errors in m, yaw errors in rad, by kind)."""
    if not record.valid:
        return [f"invalid: {record.reason}"]
    kinds = [o.kind for o in record.objects]
    problems = []
    if kinds.count("cube") != 1 or kinds.count("tube") != 1 or kinds.count("tool") != len(truth["tools"]) \
            or "unknown" in kinds:
        problems.append(f"found {kinds}, expected a cube, a tube and {len(truth['tools'])} tools")
    if "cube" in kinds:
        cube = record.by_id("cube")
        figures["corner"]["cube"] += cube_errors(cube, truth["cube"])
        figures["yaw"]["cube"].append(abs(wrap_angle(4 * (cube.pose.yaw - truth["cube"].pose.yaw))) / 4)
    if "tube" in kinds:
        tube, expected = record.by_id("tube"), truth["tube"]
        figures["corner"]["tube"] += corner_errors(tube, expected, tube.extent, expected.extent)
        figures["corner"]["free space"] += corner_errors(tube, expected, tube.free_space, expected.free_space)
        figures["yaw"]["tube"].append(abs(wrap_angle(tube.pose.yaw - expected.pose.yaw)))
    for name, expected in truth["tools"].items():
        center = expected.pose.apply(expected.extent.center)
        found = [o for o in record.of_kind("tool")
                 if np.linalg.norm(o.pose.apply(o.extent.center) - center) < 0.03]
        if len(found) != 1:
            problems.append(f"{name}: {len(found)} detections near its centre {center.round(3).tolist()}")
            continue
        tool = found[0]
        yaw_error = abs(wrap_angle(tool.pose.yaw - expected.pose.yaw))
        balanced = not hooked_end(expected.handle, [h.box for h in expected.hooks])
        if yaw_error > math.pi / 2 and balanced and abs(abs(expected.pose.yaw) - math.pi / 2) < ALONG_Y:
            expected = turned(expected)
            yaw_error = abs(wrap_angle(tool.pose.yaw - expected.pose.yaw))
        figures["yaw"]["tool"].append(yaw_error)
        if yaw_error > math.pi / 2:
            problems.append(f"{name}: seen with its back end at the front (yaw {math.degrees(tool.pose.yaw):.1f}, "
                            f"truth {math.degrees(expected.pose.yaw):.1f} degrees)")
            continue
        hooks = sorted((h.side, h.end) for h in tool.hooks)
        if hooks != sorted((h.side, h.end) for h in expected.hooks):
            problems.append(f"{name}: hooks {hooks}, expected {sorted((h.side, h.end) for h in expected.hooks)}")
            continue
        figures["corner"]["tool"] += corner_errors(tool, expected, tool.extent, expected.extent)
        figures["corner"]["handle"] += corner_errors(tool, expected, tool.handle, expected.handle)
        for truth_hook in expected.hooks:
            hook = min((h for h in tool.hooks if (h.side, h.end) == (truth_hook.side, truth_hook.end)),
                       key=lambda h: abs(tool.hook_at(h) - expected.hook_at(truth_hook)))
            at_error = abs(tool.hook_at(hook) - expected.hook_at(truth_hook))
            figures["at"].append(at_error)
            if at_error > MAX_AT_ERROR:
                problems.append(f"{name}: a {hook.side} hook at {tool.hook_at(hook):.3f} m from the back end, "
                                f"expected {expected.hook_at(truth_hook):.3f}")
            figures["corner"]["hook"] += corner_errors(tool, expected, hook.box, truth_hook.box)
    return problems


def table(figures) -> str:
    rows = [f"{'':12s} {'corners':>8s} {'median':>8s} {'max':>8s} {'(worst layout)':24s} {'yaw median':>10s} "
            f"{'max':>6s}"]
    for kind, errors in figures["corner"].items():
        mm = 1000 * np.array(errors)
        line = f"{kind:12s} {len(mm):8d} {np.median(mm):6.2f}mm {mm.max():6.2f}mm ({figures['worst'][kind][1]})"
        if figures["yaw"].get(kind):
            degrees = np.degrees(figures["yaw"][kind])
            line = f"{line:68s} {np.median(degrees):8.3f}deg {degrees.max():5.2f}deg"
        rows.append(line)
    everything = 1000 * np.concatenate([np.array(e) for e in figures["corner"].values()])
    rows.append(f"{'all':12s} {len(everything):8d} {np.median(everything):6.2f}mm {everything.max():6.2f}mm")
    at = 1000 * np.array(figures["at"])
    rows.append(f"hooks' place along the handle ({len(at)} hooks): median {np.median(at):.2f} mm, "
                f"max {at.max():.2f} mm")
    return "\n".join(rows)


def test_global_camera_sees_every_turned_object_right_over_210_random_layouts(perception_ground_truth,
                                                                             record_property):
    figures = {"corner": {k: [] for k in ("cube", "tube", "free space", "tool", "handle", "hook")},
               "yaw": {"cube": [], "tube": [], "tool": []}, "at": [], "worst": {}}
    problems = []
    for tool_set, count in LAYOUTS.items():
        layouts = Layouts(scenario_with_tool_set(tool_set))
        for seed in range(count):
            layout = randomized_scenario(layouts.scenario, seed)
            layouts.place(layout)
            truth = perception_ground_truth(layout, layouts.plant, layouts.plant_context)
            before = {kind: len(errors) for kind, errors in figures["corner"].items()}
            problems += [f"{tool_set} seed {seed}: {p}" for p in compare(layouts.record(), truth, figures)]
            for kind, errors in figures["corner"].items():
                new = errors[before[kind]:]
                if new and max(new) > figures["worst"].get(kind, (0.0, ""))[0]:
                    figures["worst"][kind] = (max(new), f"{tool_set} seed {seed}")
    summary = f"{sum(LAYOUTS.values())} layouts ({', '.join(LAYOUTS)}):\n" + table(figures)
    print(summary)
    record_property("accuracy", summary)
    assert not problems, "\n".join(problems)
    everything = np.concatenate([np.array(e) for e in figures["corner"].values()])
    assert np.median(everything) <= MEDIAN_CORNER_ERROR and everything.max() <= MAX_CORNER_ERROR, summary
    assert max(max(errors) for errors in figures["yaw"].values()) <= MAX_YAW_ERROR, summary


# Layouts of the default scenario where the camera looks over the tube's wall at a cube against it, with the tube
# turned 35-40 degrees: the wall hides a strip of the cube's face that ends in a cut corner. 9124 is a held-out
# run's layout where no cube was found: the mouth at (0.604, -0.231), the tube at -40.0 degrees, the cube against
# its right wall 0.078 m deep.
CUBE_BY_THE_WALL_SEEDS = (50267, 50346, 9124)


def test_cube_against_the_wall_the_camera_looks_over_is_found(perception_ground_truth):
    layouts = Layouts(LoadScenario(MODELS_DIR / "scenarios" / "default.yaml"))
    for seed in CUBE_BY_THE_WALL_SEEDS:
        layout = randomized_scenario(layouts.scenario, seed)
        layouts.place(layout)
        record = layouts.record()
        assert record.valid, f"seed {seed}: {record.reason}"
        truth = perception_ground_truth(layout, layouts.plant, layouts.plant_context)
        assert max(cube_errors(record.by_id("cube"), truth["cube"])) <= MAX_CORNER_ERROR, f"seed {seed}"
