"""The version space of Algorithm 2 as Python sees it: every call into the ILP core (prolog/version_space.pl) and
prolog/learner.pl, and what comes back as named records, each read from its Prolog term here and nowhere else.

`VersionSpace` holds the term version_space(Hs, Hg, Positives, Negatives) and asks the ILP core to update it,
the learner to choose a tool or an experiment and to say when it has converged. The records:

  Candidate    a tool and one of its hooks that the robot could try in a state, with the example trying it gives
               (learner:candidates/2's Tool-Hook-Example)
  Option       a configuration (a ground term naming where the cube would be) with the candidates of the state
               the robot expects there (Config-Candidates)
  ToolChoice   the paper's tool selection (learner:select_tool/4)
  Experiment   the next experiment (learner:choose_experiment/6)
  Untested     a condition of h_s that learning never tested, and why (learner:converged/3)
  NewAction    the new action a demonstration shows (learner:tool_action_model/3)
  Bounds       h_s and h_g as readable Prolog, with their sizes
"""

import dataclasses as dc
from pathlib import Path

from diagrams.scenario import ScenarioError
from systems.messages import TASK_GOAL, Term
from systems.prolog_engine import PrologError, Var
from systems.translator import abstract_layer


class LearningError(ScenarioError):
    """A learning run that cannot start or go on; the message says why."""


def prolog():
    engine = abstract_layer()
    for name in ("version_space", "learner"):
        engine.load_project_file(name)
    return engine


def _pair(a, b) -> Term:
    return Term("-", (a, b))


@dc.dataclass(frozen=True)
class Candidate:
    tool: str
    hook: str
    example: Term

    @classmethod
    def of_term(cls, term: Term) -> "Candidate":
        pair, example = term.args
        return cls(*pair.args, example)

    def term(self) -> Term:
        return _pair(_pair(self.tool, self.hook), self.example)


def candidates(state) -> tuple[Candidate, ...]:
    """One candidate per tool the gripper can hold and hook of the abstract state, in standard order."""
    return tuple(map(Candidate.of_term, prolog().once("learner:candidates", list(state), Var("Cs"))["Cs"]))


@dc.dataclass(frozen=True)
class Option:
    config: Term
    candidates: tuple[Candidate, ...]

    def term(self) -> Term:
        return _pair(self.config, [c.term() for c in self.candidates])


@dc.dataclass(frozen=True)
class ToolChoice:
    """choice(Tool, Hook, Example, Score, How): How is exploit when the tool satisfies h_g, beyond_version_space
    when no candidate does and this one covers most of h_s."""

    tool: str
    hook: str
    example: Term
    score: float
    how: str

    @property
    def satisfies_hg(self) -> bool:
        return self.how == "exploit"


@dc.dataclass(frozen=True)
class Experiment:
    """experiment(Config, Tool, Hook, Example, Score, How, Tested): How is exploit, test or beyond_version_space;
    Tested the conditions of h_s the experiment violates, as text."""

    config: Term
    tool: str
    hook: str
    example: Term
    score: float
    how: str
    tested: tuple[str, ...]


@dc.dataclass(frozen=True)
class Untested:
    """untested(Text, Reason): Reason is no_candidate_violates or violating_it_also_violates_hg."""

    literal: str
    reason: str

    def to_json(self) -> dict:
        return {"literal": self.literal, "reason": self.reason}

    @classmethod
    def from_json(cls, data: dict) -> "Untested":
        return cls(data["literal"], data["reason"])


@dc.dataclass(frozen=True)
class NewAction:
    """action(tool_action, Pre, Add, Delete): the change that took the cube out of the tube and that no known action
    explains; Pre is the state before it, Add and Delete what it added and removed."""

    pre: tuple[Term, ...]
    add: tuple[Term, ...]
    delete: tuple[Term, ...]

    def texts(self) -> dict[str, list[str]]:
        return {"pre": [str(t) for t in self.pre], "add": [str(t) for t in self.add],
                "delete": [str(t) for t in self.delete]}


def new_action(states: list[list]) -> NewAction | None:
    """The new action of a sequence of abstract states, None when the cube never comes out of the tube in them."""
    found = prolog().once("learner:tool_action_model", states, TASK_GOAL, Var("Action"))
    return None if found is None else NewAction(*(tuple(part) for part in found["Action"].args[1:]))


def example(state, tool: str, hook: str) -> Term | None:
    """The example of trying `tool` with `hook` in the abstract state; None when the state has no cube in a tube or
    `hook` is not one of the tool's."""
    found = prolog().once("learner:example", list(state), tool, hook, Var("E"), Var("Found"))
    return found["E"] if found["Found"] == "true" else None


@dc.dataclass(frozen=True)
class Bounds:
    hs: str
    hg: str
    hs_size: int  # body literals
    hg_size: int

    def to_json(self) -> dict:
        return dc.asdict(self)

    @classmethod
    def from_json(cls, data: dict) -> "Bounds":
        return cls(data["hs"], data["hg"], data["hs_size"], data["hg_size"])


def hypothesis_text(clause: Term) -> str:
    return prolog().once("learner:hypothesis_text", clause, Var("Text"))["Text"].strip()


def _body(clause: Term) -> list:
    """The body of clause(Head, Body, Types)."""
    return clause.args[1]


@dc.dataclass(frozen=True)
class VersionSpace:
    """The Prolog term version_space(Hs, Hg, Positives, Negatives); h_g shares h_s's variables, so the
    term is always passed whole."""

    term: Term

    @classmethod
    def from_demonstration(cls, example: Term) -> "VersionSpace":
        return cls(prolog().once("version_space:init_version_space", example, Var("VS"))["VS"])

    @classmethod
    def from_file(cls, path: Path) -> "VersionSpace":
        """The version space of a hypothesis.pl that `tooluse learn` wrote; a file Prolog cannot read is a
        LearningError naming the file, the line and the column."""
        try:
            return cls(prolog().once("learner:read_hypothesis_file", str(path), Var("VS"))["VS"])
        except PrologError as error:
            if error.term == Term("error", (Term("existence_error", ("learned_hypothesis", str(path))),
                                            error.term.args[1])):
                raise LearningError(f"--hypothesis: {str(path)!r} holds no learned/2 fact: it is not a hypothesis "
                                    f"file written by tooluse learn") from None
            raise LearningError(f"--hypothesis: {error.message}") from None

    def write_file(self, path: Path, comment: str) -> None:
        """hypothesis.pl: h_s and h_g as readable Prolog, and both bounds as from_file reads them back."""
        prolog().once("learner:write_hypothesis_file", str(path), self.term, comment)

    def updated(self, label: str, example: Term) -> "VersionSpace":
        """The version space after a positive or negative example."""
        result = prolog().once("version_space:update_version_space", self.term, label, example, Var("VS"))
        if result is None:
            raise LearningError(f"the ILP core could not take a {label} example")
        return VersionSpace(result["VS"])

    @property
    def hs(self) -> Term:
        """h_s, clause(Head, Body, Types)."""
        return self.term.args[0]

    def hg_clause(self) -> Term:
        """h_g as a clause with h_s's head and typing."""
        return prolog().once("version_space:hg_clause", self.hs, self.term.args[1], Var("C"))["C"]

    def bounds(self) -> Bounds:
        hg = self.hg_clause()
        return Bounds(hypothesis_text(self.hs), hypothesis_text(hg), len(_body(self.hs)), len(_body(hg)))

    def experiment_hypothesis(self, how: str = "exploit") -> list:
        """The tool_pose clause an experiment chosen `how` runs with, as [Head | Body]."""
        return prolog().once("learner:experiment_hypothesis", self.term, how, Var("H"))["H"]

    def select_tool(self, state, tried: list[tuple[str, str]]) -> ToolChoice | None:
        """The paper's tool selection among the candidates of the abstract state less the (tool, hook) pairs
        `tried`; None when none is left."""
        pairs = [_pair(tool, hook) for tool, hook in tried]
        options = [c.term() for c in candidates(state)]
        result = prolog().once("learner:select_tool", self.term, options, pairs, Var("Choice"))
        return None if result is None else ToolChoice(*result["Choice"].args)

    def choose_experiment(self, options: list[Option], tried: list[tuple[Term, str, str]], successes: int,
                          k: int) -> Experiment | None:
        """The next experiment among the options (the current configuration first), less the (config, tool,
        hook) `tried`, by the longest run of `successes` so far and K; None when the current configuration has no
        untried candidate and no test is due."""
        tried_terms = [_pair(_pair(config, tool), hook) for config, tool, hook in tried]
        result = prolog().once("learner:choose_experiment", self.term, [o.term() for o in options], tried_terms,
                               successes, k, Var("E"))
        if result is None:
            return None
        config, tool, hook, example, score, how, tested = result["E"].args
        return Experiment(config, tool, hook, example, score, how, tuple(tested))

    def converged(self, options: list[Option]) -> list[Untested] | None:
        """When h_s and h_g agree on every candidate of the options, the conditions of h_s that learning never
        tested, each with the reason it could not be tested; None while the version space can still shrink."""
        result = prolog().once("learner:converged", self.term, [o.term() for o in options], Var("U"))
        return None if result is None else [Untested(*u.args) for u in result["U"]]
