"""The teacher's pointing: which of the tools perception sees is the one the scenario names.

The robot numbers the tools it sees (tool_1, tool_2, ...); a person names them as the scenario does (tool_a, ...).
`tool_chooser` gives an episode's choice from its first look: the teacher points at the tool of the scenario,
the one whose handle covers the place where that tool lies; a perception id is taken as it is.
"""

from diagrams.experiments.episode import Choice, Chooser
from diagrams.scenario import Scenario, ScenarioError
from systems.messages import PrimitiveStates


class ToolChoiceError(ScenarioError):
    """A tool to use that names no tool of the scenario and no tool perception sees."""


def _lies_under(placement, tool) -> bool:
    """Whether a detected tool's handle holds the point where a tool of the scenario lies (in the tool's frame)."""
    x, y = tool.pose.inverse().apply((placement.x, placement.y))
    box = tool.handle
    return box.x_min <= x <= box.x_max and box.y_min - 0.01 <= y <= box.y_max + 0.01


def teacher_tool_id(scenario: Scenario, name: str, states: PrimitiveStates) -> str:
    """The perception id of the scenario's tool `name`: the detected tool whose handle holds the point where
    that tool lies."""
    placement = {t.name: t for t in scenario.tools}.get(name)
    if placement is None:
        raise ToolChoiceError(f"{name!r} is not one of the tools {[t.name for t in scenario.tools]}")
    for tool in states.of_kind("tool"):
        if _lies_under(placement, tool):
            return tool.id
    raise ToolChoiceError(f"perception sees no tool where {name!r} lies ({placement.x}, {placement.y})")


def scenario_tool_of(scenario: Scenario, tool_id: str, states: PrimitiveStates):
    """The scenario's placement of the tool perception calls `tool_id` (None if none lies under it): what a
    person would name, for reports only; the robot never learns it."""
    tool = next((t for t in states.of_kind("tool") if t.id == tool_id), None)
    return next((p for p in scenario.tools if tool is not None and _lies_under(p, tool)), None)


def tool_chooser(scenario: Scenario, name: str | None) -> Chooser:
    """The choice of the tool `name`: a tool of the scenario (the teacher points at it), a perception id (tool_1,
    ...), or None for the scenario's teacher_tool."""
    if name is None and not scenario.teacher_tool:
        raise ToolChoiceError("--tool: the scenario names no teacher_tool, so a tool must be given")

    def choose(states: PrimitiveStates, abstract) -> Choice:
        if name is None:
            return Choice(teacher_tool_id(scenario, scenario.teacher_tool, states))
        if name in scenario.shapes:
            return Choice(teacher_tool_id(scenario, name, states))
        seen = [t.id for t in states.of_kind("tool")]
        if name in seen:
            return Choice(name)
        raise ToolChoiceError(f"--tool: {name!r} is neither a tool of the scenario {sorted(scenario.shapes)} "
                              f"nor a tool perception sees {seen}")
    return choose
