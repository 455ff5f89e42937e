"""The one vocabulary: the words of systems/messages.py are those of prolog/vocabulary.pl."""

import pytest

from systems.messages import DEPTHS, HOOK_ENDS, OBJECT_KINDS, SIDES, TASK_GOAL, Term
from systems.prolog_engine import Var, engine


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


def test_object_kinds_and_goal_agree(prolog):
    assert {s["Kind"] for s in prolog.solutions("vocabulary:object_kind", Var("Kind"))} == set(OBJECT_KINDS)
    assert prolog.once("vocabulary:task_goal", Var("Goal"))["Goal"] == TASK_GOAL
    assert isinstance(TASK_GOAL, Term)


def test_every_literal_has_one_kind(prolog):
    kinds = prolog.solutions("vocabulary:literal_kind", Var("Template"), Var("Kind"))
    names = [s["Template"].name if isinstance(s["Template"], Term) else s["Template"] for s in kinds]
    assert len(names) == len(set(names))
    assert {s["Kind"] for s in kinds} == {"type", "situation", "structure", "placement", "gripper"}
