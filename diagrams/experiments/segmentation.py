"""What the robot learns from watching an episode: the demonstration segmented by the actions it knows, and the
example of a trial (prolog/learner.pl).

The robot sees the world between actions, in the abstract states of the trace taken while the arm was at rest.
The change among them that achieved the task's goal (the cube out of the tube) and that no known action explains
is the new tool action; the literals true just before it are its preconditions, and a trial's example is made of
them, about the tool's handle in the grasp it was held in, the hook it was used with, the cube and the task's
place (the tube). Every function takes the task (systems/tasks.py).
"""

from diagrams.experiments.version_space import LearningError, NewAction, Use, example, new_action
from systems.messages import Term
from systems.tasks import task_goal, task_place


def settled_states(trace) -> list[list]:
    """The states of a trace seen while the arm was at rest, as a robot watching a demonstration sees the
    world between actions. While the arm moves, perception's cube (2 Hz) lags the tool that pushes it (10 Hz),
    and the literals between the two flicker."""
    kept = []
    for _, state, at_rest in trace:
        if at_rest and (not kept or kept[-1] != list(state)):
            kept.append(list(state))
    return kept


def tool_action_model(task: str, trace) -> NewAction | None:
    """The new action of a trace, in its settled states; None when the robot never saw the task's goal achieved."""
    return new_action(task, settled_states(trace))


def tool_action_preconditions(task: str, trace) -> tuple[Term, ...] | None:
    """The literals true before the tool action (see tool_action_model), or None."""
    action = tool_action_model(task, trace)
    return None if action is None else action.pre


def demonstration_example(task: str, trace, tool: str) -> tuple[NewAction, Use, Term]:
    """The new action model the demonstration shows, how the teacher used the tool (the grasp it held it in and the
    hook it placed behind the cube), and the first positive example: its preconditions about that handle and
    hook, the cube and the tube."""
    action = tool_action_model(task, trace)
    if action is None:
        raise LearningError(f"the demonstration never achieved the task's goal ({task_goal(task)}) as the robot saw "
                            f"it, so there is no tool action to learn from")
    held = [lit.args[1] for lit in action.pre if lit.name == "gripping" and lit.args[0] == tool]
    if not held:
        raise LearningError(f"the demonstration's tool {tool} was not seen in the gripper before it achieved the "
                            f"task's goal")
    # The teacher's hook is the one it placed against the cube; with none seen there, its first.
    hooks = [lit.args[1] for lit in action.pre if lit.name == "hook" and lit.args[0] == tool]
    hook = hook_that_pulled(action.pre, tool) or (hooks[0] if hooks else None)
    if hook is None:
        raise LearningError(f"the demonstration's tool {tool} has no hook")
    use = Use(tool, held[0], hook)
    return action, use, example_of(task, action.pre, use)


def hook_that_pulled(pre, tool: str, planned: str | None = None) -> str | None:
    """The hook of `tool` that took the cube out, from the literals true before the tool action that did (`pre`):
    one the tool pose placed against the cube's back, `planned` if it is such a hook (the placement may have pushed
    the cube to the tube's other wall, where another hook of the tool is behind it); None when no hook of the tool
    is seen against the cube's back."""
    touching = [lit.args[0] for lit in pre if lit.name == "touching" and lit.args[1:] == ("cube", "back")
                and Term("hook", (tool, lit.args[0])) in pre]
    return planned if planned in touching else (touching[0] if touching else None)


def example_of(task: str, state, use: Use) -> Term:
    found = example(task, state, use)
    if found is None:
        raise LearningError(f"no example for tool {use.tool} in the grasp of {use.handle} with hook {use.hook}: the "
                            f"state has no cube and no {task_place(task)}")
    return found
