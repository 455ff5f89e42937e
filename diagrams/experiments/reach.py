"""Whether the right arm can work in a layout: the behaviours' own arm goals, planned as the IK controller plans
them, in the controllers' own world (the robot, the table and the tube where the layout puts it).

The experimenter's view of a layout, not the robot's: the objects are where the scenario puts them
(`layout_record`), as perception would report them. For each tool, its grasp: above its grasp point, turned along
its handle, from home, then straight down (find_tool). For each hook the constraint solver can place behind the
cube (PLACEMENT_HYPOTHESIS: any hook on the cube's side touching its back face), from that grasp: up, over the
solver's pose and turned to the tube's yaw, down into the tube (position_tool), back along the tube's axis
(pull_cube) and up (move_tool_away). Each goal is solved from where the last one left the arm, as in an episode.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from diagrams.scenario import Scenario
from diagrams.scene_geometry import (
    cube_pose,
    hook_sides,
    tool_parts,
    tool_pose,
    tube_extent,
    tube_free_space,
    tube_pose,
)
from diagrams.system_config import MakeIkWorld, behaviour_settings
from systems.arm_kinematics import right_arm_indices
from systems.baxter_names import LEFT_ARM_JOINTS
from systems.behaviours import placed_gripper_pose, pulled_gripper_pose
from systems.ik_controller import joint_waypoints
from systems.messages import (
    ActiveAction,
    ArmGoal,
    Box2,
    DetectedObject,
    Hook,
    Pose2,
    PrimitiveStates,
    Term,
    bounding_box,
    box_corners,
)
from systems.perception.shapes import hook_end, hooked_end
from systems.prolog_engine import Var
from systems.tool_geometry import grasp_pose
from systems.translator import primitive_goal_of

STEP_SPACING = 0.02  # the IK controller's (diagrams/system_config.py builds it with its default)
_HANDLE, _HOOK, _CUBE, _TUBE, _SIDE = (Var(n) for n in ("Handle", "Hook", "Cube", "Tube", "Side"))
# Where a hook goes to take the cube out, whatever the end it is at: on the cube's side, against its back face.
PLACEMENT_HYPOTHESIS = [Term("tool_pose", (_HANDLE, _HOOK, _CUBE, _TUBE)), Term("in_tube_side", (_CUBE, _TUBE, _SIDE)),
                        Term("attached_side", (_HANDLE, _HOOK, _SIDE)), Term("touching", (_HOOK, _CUBE, "back"))]


def tool_object(name: str, shape, X_WB: Pose2, turn: bool | None = None) -> DetectedObject:
    """The tool of shape `shape` whose body is at X_WB, as perception reports it in a first look, in its frame T
    (docs/conventions.md, "Tool frame"; `turn`: T half a turn from the body's frame; None: T's +x at the end the
    hooks name, or where they name none, the body's frame or its turn, whichever has its yaw in (-pi/2, pi/2]);
    each hook's end is the third of the handle its centre is in."""
    parts = dict(tool_parts(shape))
    if turn is None:
        end = hooked_end(Box2(*parts["handle"]), [Box2(*box) for part, box in parts.items() if part != "handle"])
        turn = end < 0 if end else not -math.pi / 2 < X_WB.yaw <= math.pi / 2

    def in_T(box) -> Box2:
        b = Box2(*box)
        return Box2(-b.x_max, -b.y_max, -b.x_min, -b.y_min) if turn else b

    handle = in_T(parts["handle"])
    hooks = []
    for k, hook in enumerate(shape.hooks):
        for side in hook_sides(hook):
            box = in_T(parts[f"hook{k}_{side}"])
            hooks.append(Hook(box, hook_end(handle, box.center[0]),
                              side if not turn else ("right" if side == "left" else "left")))
    extent = bounding_box([corner for b in (handle, *(h.box for h in hooks)) for corner in box_corners(b)])
    pose = X_WB.compose(Pose2(0.0, 0.0, math.pi)) if turn else X_WB
    return DetectedObject("tool", name, pose, extent, handle=handle, hooks=tuple(hooks))


def layout_record(scenario: Scenario, held_tool: str | None = None) -> PrimitiveStates:
    """The cube, the tube and the tools where the scenario puts them, each tool under its scenario name."""
    half = scenario.cube.size / 2
    cube = DetectedObject("cube", "cube", cube_pose(scenario.tube, scenario.cube), Box2(-half, -half, half, half))
    tube = DetectedObject("tube", "tube", tube_pose(scenario.tube), Box2(*tube_extent(scenario.tube)),
                          free_space=Box2(*tube_free_space(scenario.tube)))
    tools = tuple(tool_object(t.name, scenario.shapes[t.name], tool_pose(t)) for t in scenario.tools)
    return PrimitiveStates(0.0, (cube, tube, *tools), held_tool=held_tool)


@dc.dataclass(frozen=True)
class Reach:
    """What the arm can do in a layout: per tool (scenario name) why its grasp cannot be carried out ('' when it
    can); per (tool, hook) the solver can place behind the cube, from a grasp that can be carried out, why its
    placement and pull cannot ('' when they can). Hooks are world.pl's part names (<tool>_hook_<N>). A report cut
    short at the first failure has nothing after it."""

    grasps: dict[str, str]
    placements: dict[tuple[str, str], str]

    @property
    def workable(self) -> bool:
        """Every grasp and every placement and pull can be carried out."""
        return not any(self.grasps.values()) and not any(self.placements.values())

    @property
    def out_of_reach(self) -> bool:
        """The arm cannot place any tool at hand behind the cube (there are hooks that could take it out, and the
        arm can carry out the placement and pull of none)."""
        return bool(self.placements) and all(self.placements.values())


class ArmReach:
    """The controllers' IK world for a scenario's robot, table and tube shape; `reach(layout)` plans the
    behaviours' arm goals in a layout of that scenario (the module's doc)."""

    def __init__(self, scenario: Scenario):
        self._world, self._plant = MakeIkWorld(scenario)
        self._context = self._world.CreateDefaultContext()
        self._plant_context = self._plant.GetMyMutableContextFromRoot(self._context)
        self._tube = self._plant.GetBodyByName("tube")
        self._tube_z = self._tube.EvalPoseInWorld(self._plant_context).translation()[2]
        q = self._plant.GetPositions(self._plant_context).copy()
        q[[self._plant.GetJointByName(n).position_start() for n in LEFT_ARM_JOINTS]] = scenario.left_arm_posture
        self._q_default = q
        self._planned_grasps = {}

    def workable(self, layout: Scenario, cubes: list[tuple[str, float]] | None = None,
                 out_of_reach: bool = False) -> bool:
        """Whether the arm can carry out every grasp, and every placement and pull, in the layout (randomize's
        `accept`); with `cubes`, for the cube at each of these places (side, depth) in turn. `out_of_reach`: a cube
        that the arm cannot take out with any tool at hand (Reach.out_of_reach) is workable too."""
        grasps, taken = self._grasps(layout, until_failure=True)
        if any(grasps.values()):
            return False
        for side, depth in cubes or [(layout.cube.side, layout.cube.depth)]:
            moved = dc.replace(layout, cube=dc.replace(layout.cube, side=side, depth=depth))
            reach = Reach(grasps, self._placements(moved, taken, until_failure=not out_of_reach))
            if not (reach.workable or out_of_reach and reach.out_of_reach):
                return False
        return True

    def graspable(self, layout: Scenario, index: int) -> bool:
        """Whether the arm can take the layout's tool number `index` (where a tool has room, diagrams/experiments/
        placement.py)."""
        return not self._grasps(layout, only=layout.tools[index].name)[0][layout.tools[index].name]

    def reach(self, layout: Scenario) -> Reach:
        """The layout's Reach, whole."""
        grasps, taken = self._grasps(layout)
        return Reach(grasps, self._placements(layout, taken))

    def _grasps(self, layout: Scenario, until_failure: bool = False, only: str | None = None):
        """Per tool (`only` that one) why its grasp fails ('' if it does not); and the tools taken, each with its
        grasp pose and the arm's configuration holding it."""
        z = _heights(layout)
        record = layout_record(layout)
        tube = record.by_id("tube")
        q_home = self._home(layout, tube.pose)
        grasps, taken = {}, []
        for tool in record.of_kind("tool"):
            if only is not None and tool.id != only:
                continue
            X_WG = grasp_pose(tool, tube.pose.yaw)
            # The same grasp in the same place is planned once (randomize asks tool by tool, then for the layout).
            key = (tool.pose, tool.handle, tube.pose, tuple(layout.right_arm_posture), tuple(z.values()))
            if key not in self._planned_grasps:
                q = q_home.copy()
                why = self._carry_out(q, [(X_WG, z["hover_height"], False), (X_WG, z["grasp_height"], True)])
                self._planned_grasps[key] = (why, q)
            grasps[tool.id], q = self._planned_grasps[key]
            if not grasps[tool.id]:
                taken.append((tool.id, X_WG, q.copy()))
            elif until_failure:
                break
        return grasps, taken

    def _placements(self, layout: Scenario, taken, until_failure: bool = False) -> dict[tuple[str, str], str]:
        """Per (tool, hook) the solver can place behind the layout's cube, of the tools `taken`, why the placement
        and pull fail ('' if they do not)."""
        z = _heights(layout)
        record = layout_record(layout)
        tube = record.by_id("tube")
        self._home(layout, tube.pose)
        margin = behaviour_settings(layout).pull_margin
        placements = {}
        for tool_id, X_WG, q in taken:
            tool = record.by_id(tool_id)
            held = dc.replace(record, held_tool=tool_id)
            for k in range(1, len(tool.hooks) + 1):
                hook = f"{tool_id}_hook_{k}"
                goal = primitive_goal_of(held, ActiveAction("position_tool", (tool_id, hook, "cube", "tube"), 0, 1,
                                                            "running", hypothesis=PLACEMENT_HYPOTHESIS))
                if not goal.solved:
                    continue  # not a hook to take the cube out with
                target = placed_gripper_pose(tool.pose, goal.tool_pose, X_WG)
                pulled = pulled_gripper_pose(dc.replace(tool, pose=goal.tool_pose), tube, target, margin)
                placements[(tool_id, hook)] = self._carry_out(q.copy(), [
                    (X_WG, z["transport_height"], True), (target, z["transport_height"], True),
                    (target, z["place_height"], True), (pulled, z["place_height"], True),
                    (pulled, z["transport_height"], True)])
                if placements[(tool_id, hook)] and until_failure:
                    return placements
        return placements

    def _home(self, layout: Scenario, X_WTube: Pose2) -> np.ndarray:
        """The IK world's configuration: the arms at home, the tube where the layout puts it."""
        self._plant.SetPositions(self._plant_context, self._q_default)
        self._plant.SetFreeBodyPose(self._plant_context, self._tube, RigidTransform(
            RotationMatrix.MakeZRotation(X_WTube.yaw), [X_WTube.x, X_WTube.y, self._tube_z]))
        q = self._plant.GetPositions(self._plant_context).copy()
        q[right_arm_indices(self._plant)] = layout.right_arm_posture
        return q

    def _carry_out(self, q: np.ndarray, moves: list[tuple[Pose2, float, bool]]) -> str:
        """Plans the moves (the gripper to a pose at a height, straight or free) one after the other from q, which
        follows the arm; why one cannot be planned, or ''."""
        for pose, z, straight in moves:
            _, reason = joint_waypoints(self._plant, self._plant_context, q,
                                        ArmGoal(1, (pose.x, pose.y, z), straight, yaw=pose.yaw), STEP_SPACING)
            if reason:
                return reason
        return ""


def _heights(layout: Scenario) -> dict[str, float]:
    """The behaviours' heights of the gripper frame, in W."""
    settings = behaviour_settings(layout)
    return {name: settings.table_z + getattr(settings, name)
            for name in ("hover_height", "grasp_height", "transport_height", "place_height")}
