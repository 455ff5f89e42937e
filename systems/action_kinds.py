"""What the action models (prolog/actions.pl) say of the actions, read from them once: the actions' names, and
those during which the gripper must keep holding the tool. An action is added in actions.pl; the behaviours
(systems/behaviours.py) and the display (systems/action_display.py) give it a behaviour and a colour, and
tests/systems/test_action_kinds.py checks that they name the same actions as the models."""

from dataclasses import dataclass
from functools import cache

from systems.prolog_engine import Var, engine
from systems.tasks import check_task


@dataclass(frozen=True)
class ActionKinds:
    names: tuple[str, ...]  # the actions of Table 1, in the order of the models
    holding: frozenset[str]  # need the tool in the gripper and leave it there (actions:keeps_tool_held/2)


@cache
def action_kinds(task: str) -> ActionKinds:
    """The actions of `task`'s models (systems/tasks.py)."""
    prolog = engine()
    prolog.load_project_file("actions")
    check_task(task)

    def names(predicate: str) -> tuple[str, ...]:
        return tuple(found["Name"] for found in prolog.solutions(predicate, task, Var("Name")))

    return ActionKinds(names("actions:action_name"), frozenset(names("actions:keeps_tool_held")))
