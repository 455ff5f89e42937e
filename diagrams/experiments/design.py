"""The robot designs the tool it needs: from the learned tool_pose clause to a tool printed into the
scene and tested by physics.

`DesignRun` looks first: one episode's first look (perception, the translator) and the learned version space's
tool selection. When a tool on the table satisfies h_g, there is nothing to design. Otherwise the design problem
is prolog/design.pl's: its scene term is what perception measured in that look (the tube's free space, the
cube's size, the wall it lies against and its depth), its limits the robot's known facts (the gripper's
opening and fingertips, where it takes a handle, the tools' thickness). The least-material tool is written out
(tool.yaml in the tool-set format, tool.stl, design.png, design.json), "printed" into the scene at a free place
the right arm can reach, and an episode of the full diagram uses it, the teacher pointing at it and the
action models holding the version space's experiment hypothesis: physics decides (outcome.json).
"""

import dataclasses as dc
import json
import math
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams

from diagrams.experiments.episode import Choice, EpisodeRun, NoChoice, Outcome, look
from diagrams.experiments.placement import ToolRoom, mouth_way
from diagrams.experiments.reach import ArmReach
from diagrams.experiments.teacher import ToolChoiceError, teacher_tool_id
from diagrams.experiments.tool_files import plot_design, write_stl, write_tool_set
from diagrams.experiments.version_space import ToolChoice, VersionSpace, prolog
from diagrams.scenario import HookShape, Scenario, ScenarioError, ToolPlacement, ToolShape
from diagrams.scenario_loading import LoadScenario
from diagrams.scene_geometry import hook_center_x, on_table, tool_boxes, tube_outline
from diagrams.system_config import tool_thickness
from systems.baxter_names import FINGERTIP_OVERLAP, GRIPPER_MAX_OPENING
from systems.messages import PrimitiveStates, Term, bounding_box
from systems.prolog_engine import PrologError, Var
from systems.tool_geometry import GRASP_OFFSET
from systems.translator import abstract_state_of

# The design's limits beyond the robot's own facts (design.pl's limits/7).
FINGER_CLEARANCE = 0.006  # the open fingertips clear the handle by 3 mm a side as they come down around it
FINGERTIP_LENGTH = 0.016  # a fingertip's extent along the handle: the basic_hard_tip box [baxter_kinematics.md 7.4]
MOUTH_CLEARANCE = 0.012  # the fingertips stay this far in front of the tube's mouth
MIN_WIDTH = 0.012  # the narrowest part perception is known to see as a part: the narrow hooks (narrow_hooks.yaml)
CLEARANCE = 0.003  # kept to the walls and the cube
MARGIN = 0.002  # over the perception tolerance, so that the printed tool, perceived, keeps the literals
PLA_DENSITY = 1240.0  # kg/m^3: the tool printed solid in PLA

# The printed tool in the scene.
PRINTED_TOOL = "printed"
PRINTED_COLOR = [0.90, 0.55, 0.10, 1.0]
PLACE_STEP = 0.01  # the grid the free place is searched on, metres
PLACE_GAP = 0.05  # between the printed tool and anything else on the table, so the fingers and perception part them


class DesignError(ScenarioError):
    """A design that cannot be made or tested; the message says why in one line."""


@dc.dataclass(frozen=True)
class DesignedTool:
    """design.pl's tool(HandleLength, HandleWidth, Thickness, [hook(Side, At, Length, Width)]): `hook_at` is the
    hook's centre's distance from the handle's back end. `assumptions` are the literals learning never tested
    that the design imposes; `placement` is the handle's centre in the tube's frame where every constraint
    holds; `minimality` is `least` or `widths_first` (design.pl's module comment)."""

    handle_length: float
    handle_width: float
    thickness: float
    hook_side: str
    hook_at: float
    hook_length: float
    hook_width: float
    assumptions: tuple[str, ...] = ()
    placement: tuple[float, float] = (0.0, 0.0)
    minimality: str = "least"

    @property
    def volume(self) -> float:
        return self.thickness * (self.handle_length * self.handle_width + self.hook_length * self.hook_width)

    def term(self) -> Term:
        return Term("tool", (self.handle_length, self.handle_width, self.thickness,
                             [Term("hook", (self.hook_side, self.hook_at, self.hook_length, self.hook_width))]))

    def shape(self) -> ToolShape:
        """The tool in the scenario's tool-set format."""
        return ToolShape(self.handle_length, self.handle_width, self.thickness,
                         [HookShape(self.hook_length, self.hook_width, side=self.hook_side, at=self.hook_at)],
                         mass=round(PLA_DENSITY * self.volume, 4))


def tool_term_of_shape(shape: ToolShape) -> Term:
    """design.pl's tool term of a tool-set shape with one hook on one side."""
    if len(shape.hooks) != 1 or shape.hooks[0].side not in ("left", "right"):
        raise DesignError(f"a designed tool has one hook on one side, got {shape.hooks}")
    hook = shape.hooks[0]
    at = shape.handle_length / 2 - hook_center_x(shape, hook)
    return Term("tool", (shape.handle_length, shape.handle_width, shape.thickness,
                         [Term("hook", (hook.side, at, hook.length, hook.width))]))


def design_prolog():
    engine = prolog()
    engine.load_project_file("design")
    return engine


def read_version_space(path: Path) -> VersionSpace:
    if not path.is_file():
        raise DesignError(f"--hypothesis: {str(path)!r} does not exist")
    return VersionSpace.from_file(path)


# ----------------------------------------------------------------------------------------------------------------
# The design problem's terms.

def design_limits(thickness: float) -> Term:
    """limits(MaxOpening, FingerMargin, Outside, Thickness, MinWidth, Clearance, Margin) from the robot's facts:
    the fingers' stroke; the overlap of the fingertips and their clearance; the handle the grasp needs in front
    of the mouth (the gripper takes it GRASP_OFFSET behind its front end, the fingertips' half length beyond
    that, and their clearance to the mouth); the tools' one thickness that perception knows."""
    outside = GRASP_OFFSET + FINGERTIP_LENGTH / 2 + MOUTH_CLEARANCE
    return Term("limits", (GRIPPER_MAX_OPENING, FINGERTIP_OVERLAP + FINGER_CLEARANCE, outside, thickness,
                           MIN_WIDTH, CLEARANCE, MARGIN))


def perceived_scene(states: PrimitiveStates) -> Term:
    """scene(InnerLength, InnerWidth, CubeSize, CubeSide, CubeDepth) from what perception saw: the tube's free
    space and the cube's footprint in the tube's frame."""
    if not states.valid:
        raise DesignError(f"perception: {states.reason}")
    tubes, cubes = states.of_kind("tube"), states.of_kind("cube")
    if len(tubes) != 1 or len(cubes) != 1:
        raise DesignError(f"the first look shows {len(tubes)} tube(s) and {len(cubes)} cube(s); the design needs "
                          f"one of each")
    tube, cube = tubes[0], cubes[0]
    free = tube.free_space
    in_tube = bounding_box(tube.pose.inverse().apply(cube.corners()))
    side = "left" if in_tube.center[1] > free.center[1] else "right"
    size = max(cube.extent.width_x, cube.extent.width_y)
    depth = max(0.0, in_tube.x_min - free.x_min)
    return Term("scene", (free.width_x, free.width_y, size, side, depth))


def scene_text(scene: Term) -> str:
    length, width, size, side, depth = scene.args
    return (f"tube free space {1000 * length:.1f} x {1000 * width:.1f} mm, cube {1000 * size:.1f} mm against the "
            f"{side} wall {1000 * depth:.1f} mm deep")


CONSTRAINT_MEANINGS = {
    "least_width": "every part at least {min_width} mm wide",
    "hook_on_handle": "the hook along the handle, at most half as wide as the handle is long",
    "gripper_holds": "a handle the gripper can hold, at most {max_handle} mm wide",
    "between_walls": "the tool clear of the tube's walls",
    "beside_cube": "the handle beside the cube on its open side",
    "hook_behind_cube": "the hook behind the cube",
    "hook_spans_cube": "the hook across the cube's back face",
    "before_back_wall": "the handle clear of the tube's back wall",
    "grip_outside_tube": "the grasp {outside} mm in front of the mouth",
    "learned": "a literal of h_g",
    "assumed": "an untested literal of h_s",
    "chosen": "the design's choice",
    "given": "the given tool",
}


def constraint_text(name, limits: Term) -> str:
    """A constraint's name as design.pl gives it, with what it means."""
    opening, finger_margin, outside = limits.args[:3]
    key = name.name if isinstance(name, Term) else str(name)
    meaning = CONSTRAINT_MEANINGS.get(key, "").format(
        min_width=f"{1000 * limits.args[4]:g}", max_handle=f"{1000 * (opening - finger_margin):.1f}",
        outside=f"{1000 * outside:g}")
    return f"{name} ({meaning})" if meaning else str(name)


def no_design_message(why: Term, scene: Term, limits: Term) -> str:
    if why.name == "conflict":
        names = "; ".join(constraint_text(n, limits) for n in why.args[0])
        return f"no tool can be designed for the {scene_text(scene)}: these constraints cannot hold together: {names}"
    if why.name == "configuration_fails":
        return f"the learned clause says nothing for the {scene_text(scene)}: {why.args[0]} does not hold there"
    return f"no tool can be designed: {why}"


def design_tool(space: VersionSpace, scene: Term, limits: Term) -> DesignedTool:
    """design.pl's least-material tool, or a DesignError naming the constraints that cannot hold."""
    try:
        result = design_prolog().once("design:design_tool", space.term, scene, limits, Var("R"))["R"]
    except PrologError as error:
        raise DesignError(f"the design problem is malformed: {error.message}") from None
    if result.name == "no_design":
        raise DesignError(no_design_message(result.args[0], scene, limits))
    tool, assumptions, placement, minimality = result.args
    length, width, thickness, (hook,) = tool.args
    side, at, hook_length, hook_width = hook.args
    return DesignedTool(float(length), float(width), float(thickness), side, float(at), float(hook_length),
                        float(hook_width), tuple(str(a) for a in assumptions),
                        (float(placement.args[0]), float(placement.args[1])), str(minimality))


def check_tool(space: VersionSpace, scene: Term, limits: Term, tool: Term) -> Term:
    """design.pl's check_tool/5: fits(placement(X, Y)) or no_design(Why)."""
    return design_prolog().once("design:check_tool", space.term, scene, limits, tool, Var("R"))["R"]


def design_constraints(space: VersionSpace, scene: Term, limits: Term, tool: DesignedTool) -> list[dict]:
    """The constraints of the design problem for the tool (design.pl's tool_constraints/5), each named with what
    it means and whether the tool as written out (its dimensions rounded to micrometres) meets it: those in the
    conflict check_tool/5 finds do not."""
    found = design_prolog().once("design:tool_constraints", space.term, scene, limits, tool.term(), Var("Names"))
    if found is None:
        raise DesignError(f"the designed tool's hook is on a side the learned clause rules out: {tool}")
    checked = check_tool(space, scene, limits, tool.term())
    unmet = set(checked.args[0].args[0]) if checked.name == "no_design" and checked.args[0].name == "conflict" \
        else set()
    return [{"constraint": constraint_text(name, limits), "met": name not in unmet} for name in found["Names"]]


# ----------------------------------------------------------------------------------------------------------------
# The printed tool's place on the table.

def with_printed_tool(scenario: Scenario, shape: ToolShape, place: tuple[float, float]) -> Scenario:
    """The scenario with the printed tool's handle centre at `place` (x, y), in memory, unchecked: the layout a
    place is judged in."""
    placement = ToolPlacement(PRINTED_TOOL, PRINTED_TOOL, place[0], place[1], list(PRINTED_COLOR))
    return dc.replace(scenario, tools=[*scenario.tools, placement], shapes={**scenario.shapes, PRINTED_TOOL: shape})


def free_place(scenario: Scenario, shape: ToolShape) -> tuple[float, float]:
    """The place (x, y) of the printed tool's handle centre, nearest the tools already on the table (the tube if
    there are none), on a PLACE_STEP grid, where it lies on the table and has room (diagrams/experiments/
    placement.py): PLACE_GAP from the tube, the way into its mouth and every tool, in the global camera's view,
    and where the right arm can take it."""
    table, tube = scenario.table, scenario.tube
    taken = [([tube_outline(tube)], PLACE_GAP), ([mouth_way(tube)], PLACE_GAP)]
    taken += [(tool_boxes(p, scenario.shapes[p.name]), PLACE_GAP) for p in scenario.tools]
    anchor = (np.mean([p.x for p in scenario.tools]), np.mean([p.y for p in scenario.tools])) if scenario.tools \
        else (tube.mouth_x, tube.center_y)
    xs = np.arange(table.x_min, table.x_max + 1e-9, PLACE_STEP)
    ys = np.arange(table.y_min, table.y_max + 1e-9, PLACE_STEP)
    grid = sorted(((round(float(x), 3), round(float(y), 3)) for x in xs for y in ys),
                  key=lambda p: (math.hypot(p[0] - anchor[0], p[1] - anchor[1]), p))
    room = ToolRoom(scenario, ArmReach(scenario))
    printed = len(scenario.tools)
    for place in grid:
        layout = with_printed_tool(scenario, shape, place)
        if on_table(tool_boxes(layout.tools[printed], shape), table) and room.has_room(layout, printed, taken):
            return place
    raise DesignError(f"no free place on the table where the right arm can take the printed tool "
                      f"({shape.handle_length:.3f} m long)")


def printed_scenario(scenario_path: Path, scenario: Scenario, tool_set: Path, shape_name: str,
                     place: tuple[float, float]) -> Scenario:
    """The scenario with the printed tool on the table: its tool set added, the tool placed at `place`."""
    placement = ToolPlacement(PRINTED_TOOL, shape_name, place[0], place[1], list(PRINTED_COLOR))
    return LoadScenario(scenario_path, overrides={
        "tool_sets": [*scenario.tool_sets, str(tool_set.resolve())],
        "tools": [*(dc.replace(p) for p in scenario.tools), placement]})


# ----------------------------------------------------------------------------------------------------------------
# The run.

def scenario_tool_name(scenario: Scenario, tool_id: str, states: PrimitiveStates) -> str | None:
    """The scenario's name of the tool perception calls `tool_id` (the teacher's pointing, backwards)."""
    for placement in scenario.tools:
        try:
            if teacher_tool_id(scenario, placement.name, states) == tool_id:
                return placement.name
        except ToolChoiceError:
            continue
    return None


@dc.dataclass
class DesignReport:
    """What a design run did: `status` is `designed` (then `tool`, `place` and `outcome`) or `not_needed` (then
    `satisfying`, the tool on the table that satisfies h_g); `constraints` are those of its design problem
    (design_constraints)."""

    status: str
    scene: Term
    limits: Term
    satisfying: str = ""
    tool: DesignedTool | None = None
    place: tuple[float, float] | None = None
    outcome: Outcome | None = None
    files: list[Path] = dc.field(default_factory=list)
    constraints: list[dict] = dc.field(default_factory=list)


class DesignRun:
    """`tooluse design`: look, select by the version space, design when nothing at hand satisfies h_g, write the
    design out, print it into the scene and test it in one episode (see the module's doc)."""

    def __init__(self, hypothesis: Path, scenario_path: Path, out: Path, record: bool = False,
                 time_limit: float = 60.0):
        self.space = read_version_space(Path(hypothesis))
        self.scenario_path = Path(scenario_path)
        self.scenario = LoadScenario(self.scenario_path)
        self.out, self.record, self.time_limit = Path(out), record, time_limit

    def first_look(self) -> tuple[PrimitiveStates, ToolChoice | None]:
        """The first look at the scenario and the version space's selection in it (None when the table has no
        tool with a hook, or perception cannot be trusted)."""
        states = look(self.scenario)
        task = self.scenario.task
        return states, self.space.select_tool(task, abstract_state_of(task, states), []) if states.valid else None

    def run(self) -> DesignReport:
        states, selection = self.first_look()
        scene = perceived_scene(states)
        limits = design_limits(tool_thickness(self.scenario))
        if selection is not None and selection.satisfies_hg:
            tool_id = selection.use.tool
            name = scenario_tool_name(self.scenario, tool_id, states)
            return DesignReport("not_needed", scene, limits, satisfying=f"{tool_id} ({name})" if name else tool_id)
        tool = design_tool(self.space, scene, limits)
        self.out.mkdir(parents=True, exist_ok=True)
        shape = tool.shape()
        shape_name = f"designed_hook_{tool.hook_side}_back"
        tool_set = self.out / "tool.yaml"
        write_tool_set(tool_set, shape_name, shape, f"The tool tooluse design made for the {scene_text(scene)} "
                                                    f"({self.scenario_path.name}).")
        place = free_place(self.scenario, shape)
        printed = printed_scenario(self.scenario_path, self.scenario, tool_set, shape_name, place)
        files = [tool_set, self.out / "tool.stl", self.out / "design.png"]
        write_stl(files[1], shape)
        plot_design(files[2], tool, scene)
        meshcat = Meshcat(MeshcatParams(host="localhost")) if self.record else None
        outcome = self._test(printed, meshcat)
        files.append(self.out / "outcome.json")
        outcome.write(files[-1])
        report = DesignReport("designed", scene, limits, tool=tool, place=place, outcome=outcome, files=files,
                              constraints=design_constraints(self.space, scene, limits, tool))
        files.append(self.out / "design.json")
        files[-1].write_text(json.dumps(design_record(report), indent=1) + "\n")
        if self.record:
            files.append(self.out / "replay.html")
            files[-1].write_text(meshcat.StaticHtml())
        return report

    def _test(self, printed: Scenario, meshcat: Meshcat | None) -> Outcome:
        """One episode with the printed tool: the teacher points at it; the action models hold the version
        space's experiment hypothesis."""
        def point_at_printed(states, abstract) -> Choice:
            if not states.valid:
                raise NoChoice(f"perception: {states.reason}")
            return Choice(teacher_tool_id(printed, PRINTED_TOOL, states), hypothesis=self.space.general_hypothesis())
        run = EpisodeRun(printed, choose=point_at_printed, meshcat=meshcat)
        outcome = run.run(time_limit=self.time_limit)
        run.close()
        return outcome


def design_record(report: DesignReport) -> dict:
    tool = report.tool
    return {"scene": dict(zip(("inner_length", "inner_width", "cube_size", "cube_side", "cube_depth"),
                              report.scene.args, strict=True)),
            "limits": dict(zip(("max_opening", "finger_margin", "outside", "thickness", "min_width", "clearance",
                                "margin"), report.limits.args, strict=True)),
            "tool": {k: v for k, v in dc.asdict(tool).items() if k not in ("assumptions", "placement")},
            "assumptions": list(tool.assumptions), "constraints": report.constraints,
            "placement_in_tube": list(tool.placement),
            "volume_m3": tool.volume, "mass_kg": tool.shape().mass, "printed_at": list(report.place),
            "outcome": report.outcome.result, "reason": report.outcome.reason}
