"""The tasks the robot knows (prolog/task.pl, each a module of its own: prolog/tube_task.pl, prolog/reach_task.pl),
and what the Python side reads of a task from its module: its goal and the kind of the object the tool pose is
relative to (its place: the tube, or the reach task's zone, whose frame the solver's pose is in). A scenario names
its task (diagrams/scenario.py); the systems are told it (diagrams/system_config.py)."""

from functools import cache

from systems.messages import Term
from systems.prolog_engine import Var, engine

TASKS = ("tube", "reach")


def _task_layer():
    prolog = engine()
    prolog.load_project_file("task")
    return prolog


def check_task(task: object) -> str:
    """`task` if it names a task; otherwise a ValueError naming it."""
    if task not in TASKS:
        raise ValueError(f"task must be one of {TASKS}, got {task!r}")
    return task


@cache
def task_goal(task: str) -> Term:
    """The literal that holds once `task` is done (task:task_goal/2), e.g. out_of_tube(cube, tube)."""
    return _task_layer().once("task:task_goal", check_task(task), Var("Goal"))["Goal"]


@cache
def task_place(task: str) -> str:
    """The kind of object the tool pose of `task` is relative to (task:task_place/2): tube or zone."""
    return _task_layer().once("task:task_place", check_task(task), Var("Kind"))["Kind"]
