"""Speed of the abstract layer: translating a record, planning, solving. Figures are measured and reported,
never asserted.

The record is the full test scene made in code: the tube, the cube against its left wall 0.08 deep, and
five tools on the table (hook left at the back, hook right at the back, T, straight stick, hook left at
the front). Every repeat times a new input: a tool or the cube moved by a few millimetres, so the world model
computes every literal again and the solver solves again; the plan is made from that record's abstract state.
"""

import math
import statistics
import time
from collections.abc import Callable
from dataclasses import replace

from systems.messages import ActiveAction, Box2, DetectedObject, Hook, Pose2, PrimitiveStates
from systems.planner import default_hypothesis, make_plan
from systems.tasks import task_goal
from systems.translator import abstract_state_of, primitive_goal_of

TASK = "tube"  # the record's scene is the tube task's

# (id, handle box, hooks as (box, end, side)) in metres, W.
_TOOLS = (
    ("tool_1", (0.42, -0.32, 0.72, -0.30), [((0.69, -0.30, 0.72, -0.25), "back", "left")]),
    ("tool_2", (0.42, -0.42, 0.72, -0.40), [((0.69, -0.47, 0.72, -0.42), "back", "right")]),
    ("tool_3", (0.42, -0.50, 0.72, -0.48),
     [((0.69, -0.48, 0.72, -0.43), "back", "left"), ((0.69, -0.55, 0.72, -0.50), "back", "right")]),
    ("tool_4", (0.42, -0.58, 0.72, -0.56), []),
    ("tool_5", (0.42, -0.64, 0.72, -0.62), [((0.42, -0.62, 0.45, -0.56), "front", "left")]),
)


def _tool(tool_id: str, handle: tuple, hooks: list) -> DetectedObject:
    boxes = [Box2(*handle)] + [Box2(*box) for box, _, _ in hooks]
    outline = Box2(min(b.x_min for b in boxes), min(b.y_min for b in boxes),
                   max(b.x_max for b in boxes), max(b.y_max for b in boxes))
    return DetectedObject.square_to_world("tool", tool_id, outline, handle=boxes[0],
                                          hooks=tuple(Hook(Box2(*box), end, side) for box, end, side in hooks))


def bench_record(held_tool: str | None = None) -> PrimitiveStates:
    """The benchmark scene, with `held_tool` in the gripper (in grasp 1)."""
    tube = DetectedObject.square_to_world("tube", "tube", Box2(0.60, -0.12, 0.90, 0.02),
                                          free_space=Box2(0.60, -0.11, 0.89, 0.01))
    cube = DetectedObject.square_to_world("cube", "cube", Box2(0.68, -0.04, 0.73, 0.01))
    return PrimitiveStates(time=0.0, objects=(tube, cube) + tuple(_tool(*t) for t in _TOOLS), held_tool=held_tool,
                           held_grasp=None if held_tool is None else 1)


_GOLDEN = (math.sqrt(5) - 1) / 2


def nudged(states: PrimitiveStates, repeat: int) -> PrimitiveStates:
    """The record with one object moved: the cube or one of the tools in turn, by 1 to 3 mm in a direction of
    its own, a different nudge at every repeat (the golden ratio's multiples never repeat)."""
    movable = [i for i, o in enumerate(states.objects) if o.kind != "tube"]
    index = movable[repeat % len(movable)]
    step = 0.001 + 0.002 * (repeat * _GOLDEN % 1.0)
    direction = 2 * math.pi * (repeat * _GOLDEN**2 % 1.0)
    objects = list(states.objects)
    pose = objects[index].pose
    objects[index] = replace(objects[index], pose=Pose2(pose.x + step * math.cos(direction),
                                                        pose.y + step * math.sin(direction), pose.yaw))
    return replace(states, time=states.time + repeat, objects=tuple(objects))


def _microseconds(run: Callable[[object], object], inputs: list) -> dict:
    run(inputs[0])  # loads the Prolog files and warms the engine
    samples = []
    for value in inputs:
        start = time.perf_counter()
        run(value)
        samples.append((time.perf_counter() - start) * 1e6)
    return {"median_us": statistics.median(samples),
            "p90_us": statistics.quantiles(samples, n=10)[-1] if len(samples) > 1 else samples[0],
            "repeats": len(samples)}


def bench_abstract_layer(repeats: int = 200) -> dict:
    """Microseconds per translator update (record -> abstract state), per plan (Table 1 from the
    abstract state, with the expected effects) and per primitive goal of position_tool, each on a new record."""
    if repeats < 1:
        raise ValueError(f"repeats must be at least 1, got {repeats}")
    records = [nudged(bench_record(), r) for r in range(repeats)]
    held = [nudged(bench_record(held_tool="tool_1"), r) for r in range(repeats)]
    states = [abstract_state_of(TASK, record) for record in records]
    hypothesis = default_hypothesis(TASK)
    position = ActiveAction(name="position_tool", args=("tool_1", "tool_1_hook_1", "cube", "tube"), step=1,
                            plan_status="running", hypothesis=hypothesis)
    return {
        "literals": len(states[0]),
        "translator_update": _microseconds(lambda record: abstract_state_of(TASK, record), records),
        "plan": _microseconds(lambda state: make_plan(TASK, state, task_goal(TASK), hypothesis), states),
        "primitive_goal": _microseconds(lambda record: primitive_goal_of(TASK, record, position), held),
    }
