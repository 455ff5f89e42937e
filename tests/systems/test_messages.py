"""The one vocabulary: the words of systems/messages.py are those of prolog/vocabulary.pl, the tasks of
systems/tasks.py those of prolog/task.pl."""

import pytest

from systems.messages import DEPTHS, HOOK_ENDS, OBJECT_KINDS, SIDES, Term
from systems.prolog_engine import Var, engine
from systems.tasks import TASKS, check_task, task_goal, task_place


@pytest.fixture(scope="module")
def prolog():
    prolog = engine()
    prolog.load_project_file("vocabulary")
    return prolog


def words(prolog, kind: str) -> set[str]:
    return {s["Value"] for s in prolog.solutions("vocabulary:value_kind", Var("Value"), kind)}


@pytest.mark.parametrize("kind, python", [("end", HOOK_ENDS), ("side", SIDES), ("depth", DEPTHS)])
def test_value_words_agree(prolog, kind, python):
    assert words(prolog, kind) == set(python)


def test_object_kinds_agree(prolog):
    assert {s["Kind"] for s in prolog.solutions("vocabulary:object_kind", Var("Kind"))} == set(OBJECT_KINDS)


def test_tasks_agree_and_each_has_its_goal_and_place(prolog):
    prolog.load_project_file("task")
    assert tuple(s["Task"] for s in prolog.solutions("task:task", Var("Task"))) == TASKS
    assert task_goal("tube") == Term("out_of_tube", ("cube", "tube"))
    assert task_goal("reach") == Term("within_reach", ("cube", "zone"))
    assert (task_place("tube"), task_place("reach")) == ("tube", "zone")
    assert {task_place(task) for task in TASKS} <= set(OBJECT_KINDS)


def test_an_unknown_task_is_named():
    with pytest.raises(ValueError, match="task must be one of .*, got 'sweep'"):
        check_task("sweep")


def test_every_literal_has_one_kind(prolog):
    kinds = prolog.solutions("vocabulary:literal_kind", Var("Template"), Var("Kind"))
    names = [s["Template"].name if isinstance(s["Template"], Term) else s["Template"] for s in kinds]
    assert len(names) == len(set(names))
    assert {s["Kind"] for s in kinds} == {"type", "situation", "structure", "placement", "gripper"}
