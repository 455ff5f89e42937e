"""Hand-made layouts with the tube and the tools turned: the default scenario's table, cameras and tool
sets (and the unseen shapes), the tube and the cube where a case puts them, and the tools it names; and the
episodes of tests/diagrams/experiments/test_episode_rotated.py, each a layout, the tool to use and the tool-pose
hypothesis."""

import dataclasses as dc

from diagrams.scenario import Cube, ToolPlacement, Tube
from diagrams.scenario_loading import LoadScenario
from systems.messages import Term
from systems.prolog_engine import Var

from support.stations import DEFAULT_SCENARIO

TOOL_SETS = ["package://tooluse/tools/wide_hooks.yaml", "package://tooluse/tools/narrow_hooks.yaml",
             "package://tooluse/tools/unseen.yaml"]
HANDLE, HOOK, CUBE, TUBE, SIDE = Var("Handle"), Var("Hook"), Var("Cube"), Var("Tube"), Var("Side")
# The paper's pose without its condition on the hook's end: a hook in the middle, or a rake's, is placed too.
ANY_END = [Term("tool_pose", (HANDLE, HOOK, CUBE, TUBE)), Term("in_tube_side", (CUBE, TUBE, SIDE)),
           Term("attached_side", (HANDLE, HOOK, SIDE)), Term("touching", (HOOK, CUBE, "back"))]


def rotated_layout(tube_yaw_deg: float, side: str, depth: float, tools: list[tuple[str, float, float, float]],
                   mouth: tuple[float, float] = (0.60, -0.12), inner_width: float = 0.12):
    """The tube's mouth at `mouth`, its axis at `tube_yaw_deg`; the cube against its `side` wall `depth` behind
    the mouth; each tool (shape, x, y, yaw_deg) named tool_a, tool_b, ... in order, tool_a the teacher's."""
    placements = [ToolPlacement(f"tool_{chr(ord('a') + i)}", shape, x, y, yaw_deg=yaw)
                  for i, (shape, x, y, yaw) in enumerate(tools)]
    return LoadScenario(DEFAULT_SCENARIO, {
        "tube": Tube(mouth_x=mouth[0], center_y=mouth[1], inner_width=inner_width, yaw_deg=tube_yaw_deg),
        "cube": Cube(side=side, depth=depth), "tool_sets": TOOL_SETS, "tools": placements,
        "teacher_tool": placements[0].name})


@dc.dataclass(frozen=True)
class RotatedEpisode:
    """A layout (rotated_layout's arguments), the scenario's name of the tool to use, and the hypothesis the
    planner uses (None: the paper's)."""

    layout: dict
    tool: str = "tool_a"
    hypothesis: list | None = None

    def scenario(self):
        return rotated_layout(**self.layout)


BACK_HOOKS = [("narrow_hook_left_back", 0.60, -0.40, 0.0), ("hook_right_back", 0.60, -0.55, 0.0)]
BACK_HOOKS_RIGHT = [("narrow_hook_left_back", 0.60, -0.45, 0.0), ("hook_right_back", 0.60, -0.60, 0.0)]
ROTATED_EPISODES = {
    "tube +30, cube left": RotatedEpisode(dict(tube_yaw_deg=30.0, side="left", depth=0.08, tools=BACK_HOOKS,
                                               mouth=(0.58, -0.22))),
    "tube +30, cube right": RotatedEpisode(dict(tube_yaw_deg=30.0, side="right", depth=0.08, tools=BACK_HOOKS,
                                                mouth=(0.58, -0.22)), tool="tool_b"),
    "tube -30, cube left": RotatedEpisode(dict(tube_yaw_deg=-30.0, side="left", depth=0.08, tools=BACK_HOOKS_RIGHT,
                                               mouth=(0.60, -0.15))),
    "tube -30, cube right": RotatedEpisode(dict(tube_yaw_deg=-30.0, side="right", depth=0.08,
                                                tools=BACK_HOOKS_RIGHT, mouth=(0.60, -0.15)), tool="tool_b"),
    # Turned by 160 degrees, the hook at the front on the left is at the back on the right in the tool's frame.
    "rotated tools (60 and 160 degrees)": RotatedEpisode(dict(
        tube_yaw_deg=0.0, side="right", depth=0.08,
        tools=[("narrow_hook_left_back", 0.62, -0.40, 60.0), ("hook_left_front", 0.62, -0.66, 160.0)]),
        tool="tool_b"),
    # A hook 0.14 m long spans 0.16 m with its handle: in a tube 0.20 m wide.
    "long hook": RotatedEpisode(dict(tube_yaw_deg=20.0, side="right", depth=0.08,
                                     tools=[("long_hook", 0.62, -0.50, -25.0)], mouth=(0.58, -0.16),
                                     inner_width=0.20)),
    # A hook in the middle of the handle leaves 0.15 m of handle behind the cube: the cube must be shallow.
    "middle hook, shallow cube": RotatedEpisode(dict(tube_yaw_deg=-15.0, side="left", depth=0.025,
                                                     tools=[("middle_hook", 0.62, -0.45, 35.0)], mouth=(0.58, -0.10)),
                                                hypothesis=ANY_END),
    # Hooks on both sides at 0.02 m and 0.12 m from the back end (world.pl calls them all middle: not flush).
    "rake": RotatedEpisode(dict(tube_yaw_deg=25.0, side="right", depth=0.07, tools=[("rake", 0.62, -0.45, -50.0)],
                                mouth=(0.58, -0.20)), hypothesis=ANY_END),
}
