"""What the tools at hand can do in a layout, and whether the right arm can do it: the constraint solver's placements
and the behaviours' own arm goals, planned as the IK controller plans them, in the controllers' own world (the
robot, the table and the tube where the record puts it).

A record of the layout is either the experimenter's (`layout_record`: the objects where the scenario puts them, as
perception would report them; what decides a layout before anything runs) or the robot's own (what perception
reported: what the robot knows before it acts). A way to take the cube out is a `Use`: a tool, the grasp it is
taken in (its handle object, prolog/world.pl's <tool>_grasp_<k>) and one of its hooks. For each:
- the geometry: the constraint solver (prolog/solver.pl) places the hook against the cube's back face on the cube's
  side (the tube task's; the wall's in the reach task: placement_hypothesis) keeping every constraint of
  position_tool (between the walls, before the back wall, the handle beside the cube); the literals it would have
  to leave out otherwise say why not;
- the arm: the grasp, above the grasp point turned along the handle, from home, then straight down (find_tool);
  from there up, over the solver's pose and turned to the place's yaw (the tube's, the zone's), down (into the
  tube; onto the table) (position_tool), back along the place's axis (pull_cube) and up (move_tool_away). Each goal
  is solved from where the last one left the arm, as in an episode; the first that cannot be planned says why not.
The IK world holds the task's fixture, the tube or the wall, where the record puts it.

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

from diagrams.experiments.version_space import Use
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
from systems.behaviours import clear_distance, placed_gripper_pose, pull_distance, pulled_gripper_pose
from systems.ik_controller import TABLE_CLEARANCE, joint_waypoints
from systems.messages import (
    GRASPS,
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
    grasp_id,
    hook_id,
)
from systems.perception.shapes import hook_end, hook_order, hooked_end
from systems.prolog_engine import Var
from systems.tasks import task_place
from systems.tool_geometry import grasp_point, grasp_pose
from systems.translator import primitive_goal_of

STEP_SPACING = 0.02  # the IK controller's (diagrams/system_config.py builds it with its default)
_HANDLE, _HOOK, _CUBE, _PLACE, _SIDE = (Var(n) for n in ("Handle", "Hook", "Cube", "Place", "Side"))
# Where a hook goes to take the cube out, whatever the end it is at, against the cube's back face: in the tube task
# on the cube's side, in the reach task on the wall's.
PLACEMENT_SIDES = {"tube": Term("in_tube_side", (_CUBE, _PLACE, _SIDE)), "reach": Term("against_wall", (_CUBE, _SIDE))}


def placement_hypothesis(task: str) -> list:
    """The tool_pose clause, as [Head | Body], that places a hook where it takes the cube out in `task`."""
    return [Term("tool_pose", (_HANDLE, _HOOK, _CUBE, _PLACE)), PLACEMENT_SIDES[task],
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
    each hook's end is the third of the handle its centre is in, the hooks in perception's order (hook_order)."""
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
    return DetectedObject("tool", name, pose, extent, handle=handle, hooks=hook_order(hooks))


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
class Way:
    """One way to take the cube out with a tool at hand, `use`: why the geometry does not let it ('' when the solver
    places the tool keeping every constraint), and why the arm cannot carry it out ('' when it can; None when the
    solver finds no pose at all)."""

    use: Use
    geometry: str
    arm: str | None

    @property
    def possible(self) -> bool:
        return not self.geometry and self.arm == ""


@dc.dataclass(frozen=True)
class Reach:
    """What the tools at hand can do in a layout: per (tool, grasp) why the arm cannot take the tool so ('' when it
    can); per way to take the cube out, its verdicts (Way)."""

    grasps: dict[tuple[str, int], str]
    ways: tuple[Way, ...]

    @property
    def geometry_allows(self) -> tuple[Way, ...]:
        """The ways the geometry allows, whatever the arm can do."""
        return tuple(w for w in self.ways if not w.geometry)

    @property
    def possible(self) -> tuple[Way, ...]:
        """The ways the geometry allows and the arm can carry out."""
        return tuple(w for w in self.ways if w.possible)

    @property
    def out_of_reach(self) -> bool:
        """The geometry allows some way, and the arm can carry out none."""
        return bool(self.geometry_allows) and not self.possible


class ArmReach:
    """The controllers' IK world for a scenario's robot, table and fixture shape (the tube, or the wall), and the
    behaviours' heights; `reach`
    plans the ways of a record of a layout of that scenario (the module's doc). Grasps and ways once planned are
    kept: the same tool in the same place, or the same way in the same scene, is planned once."""

    def __init__(self, scenario: Scenario):
        self._world, self._plant = MakeIkWorld(scenario)
        self._context = self._world.CreateDefaultContext()
        self._plant_context = self._plant.GetMyMutableContextFromRoot(self._context)
        self._task = scenario.task
        self._fixture = self._plant.GetBodyByName(fixture_name(scenario))
        self._fixture_z = self._fixture.EvalPoseInWorld(self._plant_context).translation()[2]
        q = self._plant.GetPositions(self._plant_context).copy()
        q[[self._plant.GetJointByName(n).position_start() for n in LEFT_ARM_JOINTS]] = scenario.left_arm_posture
        q[right_arm_indices(self._plant)] = scenario.right_arm_posture
        self._q_home = q
        settings = behaviour_settings(scenario)
        self._settings = settings
        self._z = {name: settings.table_z + getattr(settings, name)
                   for name in ("hover_height", "grasp_height", "transport_height", "place_height")}
        self._planned_grasps: dict = {}
        self._planned_ways: dict = {}

    def workable(self, layout: Scenario, cubes: list[tuple[str, float]] | None = None,
                 out_of_reach: bool = False) -> bool:
        """Whether the arm can work in the layout (randomize's `accept`): it can take every tool in some grasp,
        and, with the cube at each of `cubes` (side, depth; default: where the layout puts it), take the cube out
        some way. `out_of_reach`: a cube the geometry lets some tool take out and the arm cannot
        (Reach.out_of_reach) is workable too."""
        record = layout_record(layout)
        for tool in record.of_kind("tool"):
            if all(self._grasp(record, tool, grasp)[0] for grasp in GRASPS):
                return False
        if layout.task == "reach":
            return True  # what the arm must do with the cube is the reach task's behaviours'
        for side, depth in cubes or [(layout.cube.side, layout.cube.depth)]:
            reach = self.reach(layout_record(dc.replace(layout, cube=dc.replace(layout.cube, side=side,
                                                                                 depth=depth))))
            if not (reach.possible or out_of_reach and reach.out_of_reach):
                return False
        return True

    def graspable(self, layout: Scenario, index: int) -> bool:
        """Whether the arm can take the layout's tool number `index` in some grasp (where a tool has room,
        diagrams/experiments/placement.py)."""
        record = layout_record(layout)
        tool = record.by_id(layout.tools[index].name)
        return any(not self._grasp(record, tool, grasp)[0] for grasp in GRASPS)

    def reach(self, record: PrimitiveStates) -> Reach:
        """The record's Reach, whole: every grasp of every tool, every way of every hook."""
        grasps, ways = {}, []
        for tool in record.of_kind("tool"):
            for grasp in GRASPS:
                grasps[(tool.id, grasp)] = self._grasp(record, tool, grasp)[0]
                ways += [self.way(record, Use(tool.id, grasp_id(tool.id, grasp), hook_id(tool.id, k)))
                         for k in range(1, len(tool.hooks) + 1)]
        return Reach(grasps, tuple(ways))

    def way(self, record: PrimitiveStates, use: Use, hypothesis: list | None = None) -> Way:
        """The verdicts on taking the record's cube out as `use` says (the module's doc), the tool placed by the
        tool_pose `hypothesis` (None: the task's placement_hypothesis, the hook behind the cube). The arm's verdict
        is given whenever the solver finds a pose, even one that leaves a literal out."""
        hypothesis = placement_hypothesis(self._task) if hypothesis is None else hypothesis
        tool, place = record.by_id(use.tool), record.by_id(task_place(self._task))
        key = (use, tool.pose, tool.handle, tool.hooks, place.pose, fixture_of(record).pose, record.by_id("cube").pose,
               repr(hypothesis))
        if key not in self._planned_ways:
            self._planned_ways[key] = self._way(record, tool, place, use, hypothesis)
        return self._planned_ways[key]

    def _way(self, record: PrimitiveStates, tool: DetectedObject, place: DetectedObject, use: Use,
             hypothesis: list) -> Way:
        held = dc.replace(record, held_tool=tool.id, held_grasp=use.grasp)
        action = ActiveAction("position_tool", (tool.id, use.hook, "cube", place.id), 0, 1, "running",
                              hypothesis=hypothesis)
        goal = primitive_goal_of(self._task, held, action)
        if not goal.solved:
            return Way(use, ("the hook is not on the cube's side" if goal.reason == "preconditions_false"
                             else f"no pose: {goal.reason}"), None)
        geometry = f"the solver cannot keep {', '.join(map(str, goal.dropped))}" if goal.dropped else ""
        why, X_WG, q = self._grasp(record, tool, use.grasp)
        if why:
            return Way(use, geometry, f"the grasp: {why}")
        target = placed_gripper_pose(tool.pose, goal.tool_pose, X_WG)
        distance = pull_distance(dc.replace(tool, pose=goal.tool_pose), record.by_id("cube"), place, self._settings)
        pulled = pulled_gripper_pose(place, target, distance)
        z = self._z
        moves = [(X_WG, z["transport_height"], True), (target, z["transport_height"], True),
                 (target, z["place_height"], True), (pulled, z["place_height"], True),
                 (pulled, z["transport_height"], True)]
        if self._settings.clear_margin is not None:  # then drawn back, clear of the place (the behaviours')
            moved = dc.replace(tool, pose=pulled_gripper_pose(place, goal.tool_pose, distance))
            moves.append((pulled_gripper_pose(place, pulled, clear_distance(moved, place, self._settings)),
                          z["transport_height"], True))
        self._home(fixture_of(record).pose)
        why = self._carry_out(q.copy(), moves)
        return Way(use, geometry, f"the placement and pull: {why}" if why else "")

    def _grasp(self, record: PrimitiveStates, tool: DetectedObject, grasp: int):
        """Why the arm cannot take the tool in `grasp` ('' when it can), the grasp's pose and the arm's
        configuration holding the tool."""
        fixture = fixture_of(record)
        X_WG = grasp_pose(tool, placement_yaw(record), grasp)
        key = (X_WG, fixture.pose)
        if key not in self._planned_grasps:
            q = self._home(fixture.pose)
            why = self._carry_out(q, [(X_WG, self._z["hover_height"], False), (X_WG, self._z["grasp_height"], True)])
            self._planned_grasps[key] = (why, X_WG, q)
        return self._planned_grasps[key]

    @property
    def shoulder(self) -> np.ndarray:
        """Where the right shoulder's first joint's axis (right_s0, vertical) meets the table plane, (x, y) in W:
        the arm reaches pointing down about as far from it every way."""
        self._plant.SetPositions(self._plant_context, self._q_home)
        return self._plant.GetFrameByName(SHOULDER_FRAME).CalcPoseInWorld(self._plant_context).translation()[:2]

    def cube_reach(self, layout: Scenario) -> CubeReach:
        """The reach task's cube in the layout (CubeReach, the module's doc)."""
        record = layout_record(layout)
        q_home = self._home(fixture_of(record).pose)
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

    def _home(self, X_WFixture: Pose2) -> np.ndarray:
        """The IK world's configuration: the arms at home, the fixture at X_WFixture."""
        self._plant.SetPositions(self._plant_context, self._q_home)
        self._plant.SetFreeBodyPose(self._plant_context, self._fixture, RigidTransform(
            RotationMatrix.MakeZRotation(X_WFixture.yaw), [X_WFixture.x, X_WFixture.y, self._fixture_z]))
        return self._plant.GetPositions(self._plant_context).copy()

    def _carry_out(self, q: np.ndarray, moves: list[tuple[Pose2, float, bool]]) -> str:
        """Plans the moves (the gripper to a pose at a height, straight or free) one after the other from q, which
        follows the arm; why one cannot be planned, or ''."""
        for pose, z, straight in moves:
            _, reason = joint_waypoints(self._plant, self._plant_context, q,
                                        ArmGoal(1, (pose.x, pose.y, z), straight, yaw=pose.yaw), STEP_SPACING)
            if reason:
                return reason
        return ""
