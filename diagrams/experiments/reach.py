"""Whether the right arm can work in a layout: the behaviours' own arm goals, planned as the IK controller plans
them, in the controllers' own world (the robot, the table and the task's fixture, the tube or the wall, where the
layout puts it).

The experimenter's view of a layout, not the robot's: the objects are where the scenario puts them
(`layout_record`), as perception would report them. For each tool, its grasp: above its grasp point, turned along
its handle, from home, then straight down (find_tool). In the tube task, for each hook the constraint solver can
place behind the cube (PLACEMENT_HYPOTHESIS: any hook on the cube's side touching its back face), from that grasp:
up, over the solver's pose and turned to the tube's yaw, down into the tube (position_tool), back along the tube's
axis (pull_cube) and up (move_tool_away). Each goal is solved from where the last one left the arm, as in an
episode.

In the reach task, the cube (`CubeReach`): the gripper pointing down over the cube's top, at any yaw, cannot be
reached (the arm cannot take it), while every tool of the reach tool sets (REACH_TOOL_SETS) with a hook at its back
end on the wall's side, held at its grasp point, has its gripper within reach with the hook behind the cube (its
handle on the cube's open side, along the zone's axis) and with the cube pulled to the zone's centre.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import Solve

from diagrams.scenario import MODELS_DIR, Scenario, ToolSet
from diagrams.scene_geometry import (
    cube_extent,
    cube_pose,
    hook_sides,
    reach_cube_pose,
    tool_parts,
    tool_pose,
    tube_extent,
    tube_free_space,
    tube_pose,
    wall_extent,
    wall_pose,
    zone_extent,
    zone_pose,
)
from diagrams.station import fixture_name
from diagrams.system_config import MakeIkWorld, behaviour_settings
from systems.arm_kinematics import right_arm_indices, solve_gripper_down
from systems.baxter_names import GRIPPER_FRAME, LEFT_ARM_JOINTS
from systems.behaviours import placed_gripper_pose, pulled_gripper_pose
from systems.ik_controller import TABLE_CLEARANCE, joint_waypoints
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
from systems.tool_geometry import grasp_point, grasp_pose
from systems.translator import primitive_goal_of

STEP_SPACING = 0.02  # the IK controller's (diagrams/system_config.py builds it with its default)
_HANDLE, _HOOK, _CUBE, _TUBE, _SIDE = (Var(n) for n in ("Handle", "Hook", "Cube", "Tube", "Side"))
# Where a hook goes to take the cube out, whatever the end it is at: on the cube's side, against its back face.
PLACEMENT_HYPOTHESIS = [Term("tool_pose", (_HANDLE, _HOOK, _CUBE, _TUBE)), Term("in_tube_side", (_CUBE, _TUBE, _SIDE)),
                        Term("attached_side", (_HANDLE, _HOOK, _SIDE)), Term("touching", (_HOOK, _CUBE, "back"))]
# The reach task's cube: the tools whose hook must be able to get behind it (the tube task's tool sets), how far
# the gripper stays over the cube's top, how far the handle is from the cube's open face and the hook behind its
# far face; and how far off pointing straight down (radians) the gripper may be.
REACH_TOOL_SETS = ("wide_hooks", "narrow_hooks")
OVER_CUBE = 0.01
HANDLE_GAP = 0.01
HOOK_GAP = 0.005
DOWN_TOLERANCE = 1e-3
SHOULDER_FRAME = "right_upper_shoulder"  # its origin is on the axis of the first joint, right_s0
ON_THE_WAY = 0.8  # the second start: the solution this part of the way from the shoulder's axis to the point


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


def hook_behind_cube(tool: DetectedObject, cube, X_WCube: Pose2) -> DetectedObject | None:
    """The tool (in its frame T) placed to pull the reach task's cube (the scenario's Cube, at X_WCube, its axes
    the zone's): T along the zone's axis, its back end towards the cube's far side, its handle HANDLE_GAP from the
    cube's open face and its hook at the back on the wall's side HOOK_GAP behind the cube's far face. None for a
    tool without such a hook, or with one so long that it would reach past the cube into the wall."""
    hook = next((h for h in tool.hooks if h.end == "back" and h.side == cube.side), None)
    if hook is None or hook.box.width_y > cube.size + HANDLE_GAP:
        return None
    half = cube.size / 2
    x = half + HOOK_GAP - hook.box.x_min
    y = -half - HANDLE_GAP - tool.handle.y_max if cube.side == "left" else half + HANDLE_GAP - tool.handle.y_min
    return dc.replace(tool, pose=X_WCube.compose(Pose2(x, y)))


def layout_record(scenario: Scenario, held_tool: str | None = None) -> PrimitiveStates:
    """The cube, the tube (or the wall and the zone) and the tools where the scenario puts them, each tool under its
    scenario name. The wall's and the zone's frames are the scenario's (docs/conventions.md: perception reports
    them with +x the way away from the robot)."""
    tools = tuple(tool_object(t.name, scenario.shapes[t.name], tool_pose(t)) for t in scenario.tools)
    if scenario.task == "reach":
        zone, cube, wall = scenario.zone, scenario.cube, scenario.wall
        scene = (DetectedObject("cube", "cube", reach_cube_pose(zone, cube), Box2(*cube_extent(cube))),
                 DetectedObject("wall", "wall", wall_pose(zone, cube, wall), Box2(*wall_extent(wall))),
                 DetectedObject("zone", "zone", zone_pose(zone), Box2(*zone_extent(zone))))
        return PrimitiveStates(0.0, (*scene, *tools), held_tool=held_tool)
    cube = DetectedObject("cube", "cube", cube_pose(scenario.tube, scenario.cube), Box2(*cube_extent(scenario.cube)))
    tube = DetectedObject("tube", "tube", tube_pose(scenario.tube), Box2(*tube_extent(scenario.tube)),
                          free_space=Box2(*tube_free_space(scenario.tube)))
    return PrimitiveStates(0.0, (cube, tube, *tools), held_tool=held_tool)


def fixture_of(record: PrimitiveStates) -> DetectedObject:
    """The task's fixture in a record: the tube, or the wall."""
    return (record.of_kind("tube") or record.of_kind("wall"))[0]


def placement_yaw(record: PrimitiveStates) -> float:
    """The yaw a held tool is turned to for its placement: the tube's axis, or the zone's (its hooks towards the
    cube)."""
    return (record.of_kind("tube") or record.of_kind("zone"))[0].pose.yaw


def reach_tool_shapes() -> dict:
    """The shapes of the reach tool sets, by name."""
    shapes = {}
    for name in REACH_TOOL_SETS:
        shapes.update(yaml_load_typed(filename=str(MODELS_DIR / "tools" / f"{name}.yaml"), schema=ToolSet).tools)
    return shapes


@dc.dataclass(frozen=True)
class CubeReach:
    """The reach task's cube in a layout: why the arm could take it ('' when it cannot: the gripper pointing down
    over its top has no joint angles), and per tool shape of the reach tool sets with a back hook on the wall's
    side why its gripper cannot be where the hook is behind the cube, or where the cube is pulled to ('' when it
    can)."""

    over_cube: str
    hooks: dict[str, str]

    @property
    def suits(self) -> bool:
        """The cube out of the arm's reach, and within every such tool's."""
        return bool(self.over_cube) and bool(self.hooks) and not any(self.hooks.values())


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
    """The controllers' IK world for a scenario's robot, table and fixture shape (the tube, or the wall);
    `reach(layout)` plans the behaviours' arm goals in a layout of that scenario (the module's doc)."""

    def __init__(self, scenario: Scenario):
        self._world, self._plant = MakeIkWorld(scenario)
        self._context = self._world.CreateDefaultContext()
        self._plant_context = self._plant.GetMyMutableContextFromRoot(self._context)
        self._fixture = self._plant.GetBodyByName(fixture_name(scenario))
        self._fixture_z = self._fixture.EvalPoseInWorld(self._plant_context).translation()[2]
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
        if layout.task == "reach":
            return True  # what the arm must do with the cube is the reach task's behaviours'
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
        """The layout's Reach, whole (in the reach task, its grasps: what the arm must do with the cube is the
        reach task's behaviours')."""
        grasps, taken = self._grasps(layout)
        return Reach(grasps, self._placements(layout, taken) if layout.task == "tube" else {})

    def _grasps(self, layout: Scenario, until_failure: bool = False, only: str | None = None):
        """Per tool (`only` that one) why its grasp fails ('' if it does not); and the tools taken, each with its
        grasp pose and the arm's configuration holding it."""
        z = _heights(layout)
        record = layout_record(layout)
        fixture, yaw = fixture_of(record), placement_yaw(record)
        q_home = self._home(layout, fixture.pose)
        grasps, taken = {}, []
        for tool in record.of_kind("tool"):
            if only is not None and tool.id != only:
                continue
            X_WG = grasp_pose(tool, yaw)
            # The same grasp in the same place is planned once (randomize asks tool by tool, then for the layout).
            key = (tool.pose, tool.handle, fixture.pose, yaw, tuple(layout.right_arm_posture), tuple(z.values()))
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

    @property
    def shoulder(self) -> np.ndarray:
        """Where the right shoulder's first joint's axis (right_s0, vertical) meets the table plane, (x, y) in W:
        the arm reaches pointing down about as far from it every way."""
        self._plant.SetPositions(self._plant_context, self._q_default)
        return self._plant.GetFrameByName(SHOULDER_FRAME).CalcPoseInWorld(self._plant_context).translation()[:2]

    def cube_reach(self, layout: Scenario) -> CubeReach:
        """The reach task's cube in the layout (CubeReach, the module's doc)."""
        record = layout_record(layout)
        q_home = self._home(layout, fixture_of(record).pose)
        cube, zone = record.by_id("cube"), record.by_id("zone")
        over_cube = self._pointing_down(q_home, (cube.pose.x, cube.pose.y, layout.table.top_z + layout.cube.size
                                                 + OVER_CUBE))
        place = layout.table.top_z + behaviour_settings(layout).place_height
        # The pull brings the cube along the zone's axis to the zone's centre.
        pull = -(zone.pose.inverse().compose(cube.pose).x) * np.array([np.cos(zone.pose.yaw), np.sin(zone.pose.yaw)])
        hooks = {}
        for name, shape in reach_tool_shapes().items():
            tool = hook_behind_cube(tool_object(name, shape, Pose2(0.0, 0.0)), layout.cube, cube.pose)
            if tool is not None:
                p_WG = tool.pose.apply(grasp_point(tool.handle))
                hooks[name] = (self._pointing_down(q_home, (*p_WG, place), tool.pose.yaw)
                               or self._pointing_down(q_home, (*(p_WG + pull), place), tool.pose.yaw))
        return CubeReach(over_cube, hooks)

    def _pointing_down(self, q_home: np.ndarray, p_WG, yaw: float | None = None) -> str:
        """Why no joint angles of the right arm put the gripper pointing down at p_WG ('' when some do), along
        `yaw` (the fingers closing across a handle along it, either way round) or, None, at any yaw; clear of the
        table. Solved from home, and from the solution at a point on the way out from the shoulder (SNOPT, started
        far, now and then stops short of what the arm reaches)."""
        p = np.asarray(p_WG, float)
        q, reason = self._solve_down(q_home, p, yaw)
        if not reason:
            return ""
        shoulder = self.shoulder
        on_the_way = np.array([*(shoulder + ON_THE_WAY * (p[:2] - shoulder)), p[2]])
        q_way, failed = self._solve_down(q_home, on_the_way, yaw)
        return reason if failed else self._solve_down(q_way, p, yaw)[1]

    def _solve_down(self, q_seed: np.ndarray, p: np.ndarray, yaw: float | None) -> tuple[np.ndarray, str]:
        """One try of `_pointing_down` from q_seed: the configuration (whole) and '', or q_seed and why it failed."""
        plant, context = self._plant, self._plant_context
        arm = right_arm_indices(plant)
        if yaw is not None:
            reason = ""
            for turn in (yaw, yaw + np.pi):
                result = solve_gripper_down(plant, q_seed, p, turn, min_distance=TABLE_CLEARANCE,
                                            plant_context=context)
                if result.success:
                    q = q_seed.copy()
                    q[arm] = result.q
                    return q, ""
                reason = reason or result.reason
            return q_seed, reason
        gripper = plant.GetFrameByName(GRIPPER_FRAME)
        ik = InverseKinematics(plant, context, with_joint_limits=True)
        q = ik.q()
        prog = ik.get_mutable_prog()
        ik.AddPositionConstraint(gripper, [0, 0, 0], plant.world_frame(), p - 1e-4, p + 1e-4)
        ik.AddAngleBetweenVectorsConstraint(plant.world_frame(), [0, 0, -1], gripper, [0, 0, 1], 0, DOWN_TOLERANCE)
        ik.AddMinimumDistanceLowerBoundConstraint(TABLE_CLEARANCE)
        fixed = [i for i in range(plant.num_positions()) if i not in arm]
        prog.AddBoundingBoxConstraint(q_seed[fixed], q_seed[fixed], q[fixed])
        prog.AddQuadraticErrorCost(np.eye(len(arm)), q_seed[arm], q[arm])
        result = Solve(prog, q_seed)
        if result.is_success():
            return result.GetSolution(q), ""
        return q_seed, (f"no joint angles put {GRIPPER_FRAME} pointing down at p_WG {np.round(p, 4).tolist()} "
                        f"({result.get_solver_id().name()}: {result.get_solution_result().name})")

    def _home(self, layout: Scenario, X_WFixture: Pose2) -> np.ndarray:
        """The IK world's configuration: the arms at home, the fixture where the layout puts it."""
        self._plant.SetPositions(self._plant_context, self._q_default)
        self._plant.SetFreeBodyPose(self._plant_context, self._fixture, RigidTransform(
            RotationMatrix.MakeZRotation(X_WFixture.yaw), [X_WFixture.x, X_WFixture.y, self._fixture_z]))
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
