"""The process-wide Prolog engine: values as terms, errors as exceptions, loading files."""

import math
import subprocess
import sys
from collections import namedtuple

import numpy as np
import pytest

from systems.messages import Term
from systems.prolog_engine import PROLOG_DIR, PrologError, PrologLoadError, Var, engine


def test_one_engine_per_process():
    assert engine() is engine()


def test_values_round_trip_as_terms():
    value = [1, -2, 0.25, "tool_1", [], ["a", ["b"]], Term("box", (0.6, -0.11, 0.89, 0.01)),
             Term("in_tube", ("cube", "tube")), "héllo"]
    assert engine().once("user:=", Var("X"), value) == {"X": value}


@pytest.mark.parametrize("text", ["it's a 'quoted' atom", "foo), halt, (bar", "Upper", "a b", "", "[]"])
def test_strings_are_atoms_never_source_text(text):
    found = engine().once("user:atom_length", text, Var("N"))
    assert found == {"N": len(text)}


def test_named_variables_are_shared_within_a_call():
    found = engine().once("user:=", Term("f", (Var("A"), Var("A"))), Term("f", (1, Var("B"))))
    assert found == {"A": 1, "B": 1}


def test_anonymous_variables_are_fresh():
    assert engine().once("user:=", Term("f", (Var("_"), Var("_"))), Term("f", (1, 2))) == {}


def test_failure_is_none_and_solutions_are_all():
    assert engine().once("lists:member", 4, [1, 2, 3]) is None
    assert engine().solutions("lists:member", Var("X"), [1, 2, 3]) == [{"X": 1}, {"X": 2}, {"X": 3}]
    assert engine().solutions("lists:member", Var("X"), [1, 2, 3], limit=2) == [{"X": 1}, {"X": 2}]


@pytest.mark.parametrize("value, error", [(True, TypeError), (None, TypeError), (math.nan, ValueError),
                                          (math.inf, ValueError), (2**70, OverflowError), ({"a": 1}, TypeError)])
def test_values_without_a_prolog_form_are_refused(value, error):
    with pytest.raises(error):
        engine().once("user:=", Var("X"), value)


def test_prolog_exception_becomes_prolog_error_with_its_message():
    with pytest.raises(PrologError, match="not sufficiently instantiated") as raised:
        engine().once("user:atom_length", Var("A"), Var("N"))
    assert raised.value.term.name == "error"
    assert raised.value.term.args[0] == "instantiation_error"


def test_unknown_predicate_is_named():
    with pytest.raises(PrologError, match="no_such_module:no_such_predicate/1"):
        engine().once("no_such_module:no_such_predicate", 1)


def test_predicate_must_name_its_module():
    with pytest.raises(ValueError, match="module:name"):
        engine().once("atom_length", "a", Var("N"))


def test_loading_twice_is_harmless(tmp_path):
    source = tmp_path / "facts_twice.pl"
    source.write_text(":- module(facts_twice, [fact/1]).\n:- dynamic fact/1.\nfact(1).\n")
    engine().load(source)
    engine().once("user:assertz", Term(":", ("facts_twice", Term("fact", (2,)))))
    engine().load(source)
    assert engine().solutions("facts_twice:fact", Var("X")) == [{"X": 1}, {"X": 2}]


def test_syntax_error_names_file_and_line(tmp_path):
    source = tmp_path / "broken.pl"
    source.write_text("ok(1).\nok(2).\nbroken(X :- .\nok(3).\n")
    with pytest.raises(PrologLoadError, match="Syntax error") as raised:
        engine().load(source)
    assert raised.value.path == str(source)
    assert raised.value.line == 3
    assert str(raised.value).startswith(f"{source}:3:")


def test_a_fixed_file_loads_after_an_error(tmp_path):
    source = tmp_path / "fixed_later.pl"
    source.write_text("fixed_later(1).\nfixed_later(X :- .\n")
    with pytest.raises(PrologLoadError):
        engine().load(source)
    with pytest.raises(PrologLoadError):  # still broken: the error is reported again, not skipped
        engine().load(source)
    source.write_text("fixed_later(1).\nfixed_later(2).\n")
    engine().load(source)
    assert engine().solutions("user:fixed_later", Var("X")) == [{"X": 1}, {"X": 2}]


def test_error_in_a_directive_names_file_and_line(tmp_path):
    source = tmp_path / "bad_directive.pl"
    source.write_text("bad_directive(1).\n:- atom_length(_, _).\n")
    with pytest.raises(PrologLoadError, match="not sufficiently instantiated") as raised:
        engine().load(source)
    assert (raised.value.path, raised.value.line) == (str(source), 2)


def test_missing_file_is_named(tmp_path):
    with pytest.raises(PrologLoadError, match="no_such_file.pl"):
        engine().load(tmp_path / "no_such_file.pl")


def test_project_files_are_found_beside_the_package():
    assert (PROLOG_DIR / "world.pl").is_file()
    engine().load_project_file("world")
    assert engine().once("world:tolerance", Var("T")) == {"T": 0.005}


def test_a_long_lived_process_reads_any_number_of_atoms():
    # Each atom read stacks a string buffer in SWI-Prolog; unreleased, 2**20 of them end the process with
    # "Too many stacked strings" (a learning run reads that many). Run apart: that end is a fatal error.
    program = ("from systems.prolog_engine import Var, engine\n"
               "atoms = [f'a{i}' for i in range(1000)]\n"
               "for _ in range(1100):\n"
               "    assert engine().once('user:=', Var('X'), atoms)['X'] == atoms\n")
    run = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, timeout=120,
                         cwd=PROLOG_DIR.parent)
    assert run.returncode == 0, run.stderr[-500:]


def test_a_value_too_long_for_one_foreign_call_is_built_in_parts():
    value = [Term("in_tube", (f"cube_{i}", "tube")) for i in range(600)] + [[0.5] * 700]
    assert engine().once("user:=", Var("X"), value) == {"X": value}


def test_subclasses_go_as_their_base_types():
    Pair = namedtuple("Pair", "first second")
    found = engine().once("user:=", Var("X"), [np.float64(0.25), Pair(1, "a"), np.int64(3).item()])
    assert found == {"X": [0.25, [1, "a"], 3]}


def test_literals_come_back_sorted_by_name_then_arguments_without_duplicates():
    literals = [Term("b", ("x",)), "gripper_empty", Term("a", ("z", "y")), Term("a", ("z",)), Term("b", ("x",)),
                Term("a_b", ("c",))]
    found = engine().literals("lists:append", literals, [])
    assert found == (Term("a", ("z",)), Term("a", ("z", "y")), Term("a_b", ("c",)), Term("b", ("x",)),
                     Term("gripper_empty"))
    assert engine().literals("lists:append", [], []) == ()


def test_literals_must_have_atoms_for_arguments():
    with pytest.raises(PrologError, match="literal_of_atoms"):
        engine().literals("lists:append", [Term("at", ("cube", 0.5))], [])
    with pytest.raises(PrologError, match="Type error: `list' expected"):
        engine().literals("lists:append", [Term("a", ("b",))], Term("not_a_list", ("x",)))
    with pytest.raises(PrologError, match="lists:nth0/3 failed"):
        engine().literals("lists:nth0", 5, ["a"])
