"""Hand-made layouts with the tube and the tools turned (issue 11): the default scenario's table, cameras and tool
sets (and the unseen shapes), the tube and the cube where a case puts them, and the tools it names."""

from diagrams.scenario import Cube, LoadScenario, ToolPlacement, Tube

from support.stations import DEFAULT_SCENARIO

TOOL_SETS = ["package://tooluse/tools/wide_hooks.yaml", "package://tooluse/tools/narrow_hooks.yaml",
             "package://tooluse/tools/unseen.yaml"]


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
