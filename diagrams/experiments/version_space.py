"""The version space of Algorithm 2 as Python sees it: every call into the ILP core (prolog/version_space.pl) and
prolog/learner.pl, and what comes back as named records, each read from its Prolog term here and nowhere else.

`VersionSpace` holds the term version_space(Hs, G, Positives, Negatives) (G the general boundary: every equally
small h_g the examples leave) and asks the ILP core to update it, the learner to choose a tool or an experiment and
to say when it has converged. The records:

  Use          a tool in one of its two grasps (its handle object, world.pl's <tool>_grasp_<k>) with one of its
               hooks (learner's use(Tool, Handle, Hook))
  Candidate    a use the robot could try in a state, with the example trying it gives (learner:candidates/2's
               Use-Example)
  Option       a configuration (a ground term naming where the cube would be) with the candidates of the state
               the robot expects there (Config-Candidates)
  ToolChoice   the paper's tool selection (learner:select_tool/4)
  Experiment   the next experiment (learner:choose_experiment/6)
  Untested     a condition of h_s that learning never tested, and why (learner:untested/3)
  NewAction    the new action a demonstration shows (learner:tool_action_model/3)
  Bounds       h_s and the clauses of G as readable Prolog, with their sizes
"""

import dataclasses as dc
from pathlib import Path

from diagrams.scenario import ScenarioError
from systems.messages import Term, grasp_of
from systems.prolog_engine import PrologError, Var
from systems.translator import abstract_layer, literal_of


class LearningError(ScenarioError):
    """A learning run that cannot start or go on; the message says why."""


def prolog():
    engine = abstract_layer()
    for name in ("version_space", "learner"):
        engine.load_project_file(name)
    return engine


def _pair(a, b) -> Term:
    return Term("-", (a, b))


@dc.dataclass(frozen=True, order=True)
class Use:
    """A tool held in the grasp of its `handle` object, used by its `hook`."""

    tool: str
    handle: str
    hook: str

    @classmethod
    def of_term(cls, term: Term) -> "Use":
        return cls(*term.args)

    def term(self) -> Term:
        return Term("use", (self.tool, self.handle, self.hook))

    @property
    def grasp(self) -> int:
        """1: the hand at the end of the tool's frame's -x, 2: at its +x (world.pl)."""
        return grasp_of(self.handle)[1]


@dc.dataclass(frozen=True)
class Candidate:
    use: Use
    example: Term

    @classmethod
    def of_term(cls, term: Term) -> "Candidate":
        use, example = term.args
        return cls(Use.of_term(use), example)

    def term(self) -> Term:
        return _pair(self.use.term(), self.example)


def candidates(task: str, state) -> tuple[Candidate, ...]:
    """One candidate per tool the gripper can hold, grasp and hook of the abstract state of `task`, in standard
    order."""
    return tuple(map(Candidate.of_term, prolog().once("learner:candidates", task, list(state), Var("Cs"))["Cs"]))


@dc.dataclass(frozen=True)
class Option:
    config: Term
    candidates: tuple[Candidate, ...]

    def term(self) -> Term:
        return _pair(self.config, [c.term() for c in self.candidates])


@dc.dataclass(frozen=True)
class ToolChoice:
    """choice(Use, Example, Score, How): How is exploit when the use satisfies every clause of G,
    beyond_version_space when no candidate does and this one covers most of h_s."""

    use: Use
    example: Term
    score: float
    how: str

    @classmethod
    def of_term(cls, term: Term) -> "ToolChoice":
        use, example, score, how = term.args
        return cls(Use.of_term(use), example, score, how)

    @property
    def satisfies_hg(self) -> bool:
        return self.how == "exploit"


@dc.dataclass(frozen=True)
class Experiment:
    """experiment(Config, Use, Example, Score, How, Tested): How is exploit, test or beyond_version_space; Tested
    the conditions of h_s the experiment violates, as text."""

    config: Term
    use: Use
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
    """action(tool_action, Pre, Add, Delete): the change that achieved the task's goal (the cube out of the tube) and
    that no known action explains; Pre is the state before it, Add and Delete what it added and removed."""

    pre: tuple[Term, ...]
    add: tuple[Term, ...]
    delete: tuple[Term, ...]

    def texts(self) -> dict[str, list[str]]:
        return {"pre": [str(t) for t in self.pre], "add": [str(t) for t in self.add],
                "delete": [str(t) for t in self.delete]}


def new_action(task: str, states: list[list]) -> NewAction | None:
    """The new action of a sequence of abstract states of `task`, None when its goal is never achieved in them."""
    found = prolog().once("learner:tool_action_model", task, states, Var("Action"))
    # Prolog gives an atom literal (gripper_empty) as a plain string: each literal as a Term, as the translator's.
    return None if found is None else NewAction(*(tuple(map(literal_of, part)) for part in found["Action"].args[1:]))


def example(task: str, state, use: Use) -> Term | None:
    """The example of trying a tool in the abstract state of `task` as `use` says; None when the state has no cube
    and no place of the task (the tube) or the handle or the hook is not one of the tool's."""
    found = prolog().once("learner:example", task, list(state), use.tool, use.handle, use.hook, Var("E"),
                          Var("Found"))
    return found["E"] if found["Found"] == "true" else None


@dc.dataclass(frozen=True)
class Bounds:
    """h_s and G as readable Prolog: `hg` the clauses of G, one after the other (one clause when the examples
    leave one), `g` each of them; the sizes count body literals (every clause of G has the same)."""

    hs: str
    hg: str
    hs_size: int
    hg_size: int
    g: tuple[str, ...]

    def to_json(self) -> dict:
        return {"hs": self.hs, "hg": self.hg, "hs_size": self.hs_size, "hg_size": self.hg_size, "g": list(self.g)}

    @classmethod
    def from_json(cls, data: dict) -> "Bounds":
        return cls(data["hs"], data["hg"], data["hs_size"], data["hg_size"], tuple(data["g"]))


def hypothesis_text(clause: Term) -> str:
    return prolog().once("learner:hypothesis_text", clause, Var("Text"))["Text"].strip()


def _body(clause: Term) -> list:
    """The body of clause(Head, Body, Types)."""
    return clause.args[1]


@dc.dataclass(frozen=True)
class VersionSpace:
    """The Prolog term version_space(Hs, G, Positives, Negatives); G's clauses share h_s's variables, so the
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
        """hypothesis.pl: h_s and the clauses of G as readable Prolog, and both bounds as from_file reads them
        back."""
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

    def g_clauses(self) -> list[Term]:
        """The clauses of G, each with h_s's head and typing."""
        return [prolog().once("version_space:hg_clause", self.hs, hg, Var("C"))["C"] for hg in self.term.args[1]]

    def bounds(self) -> Bounds:
        clauses = self.g_clauses()
        texts = tuple(hypothesis_text(clause) for clause in clauses)
        return Bounds(hypothesis_text(self.hs), "\n".join(texts), len(_body(self.hs)), len(_body(clauses[0])),
                      texts)

    def experiment_hypothesis(self, example: Term) -> list:
        """The tool_pose clause an experiment with the candidate `example` runs with, as [Head | Body]: the
        conditions of the clauses of G it satisfies, h_s's placement."""
        return prolog().once("learner:experiment_hypothesis", self.term, example, Var("H"))["H"]

    def general_hypothesis(self) -> list:
        """The tool_pose clause the version space asks of any tool, as [Head | Body]: the conditions of every clause
        of G, h_s's placement."""
        return prolog().once("learner:general_hypothesis", self.term, Var("H"))["H"]

    def select_tool(self, task: str, state, tried: list[Use]) -> ToolChoice | None:
        """The paper's tool selection among the candidates of the abstract state of `task` less the uses `tried`;
        None when none is left."""
        options = [c.term() for c in candidates(task, state)]
        result = prolog().once("learner:select_tool", self.term, options, [u.term() for u in tried], Var("Choice"))
        return None if result is None else ToolChoice.of_term(result["Choice"])

    def choose_experiment(self, options: list[Option], tried: list[tuple[Term, Use]], successes: int,
                          k: int) -> Experiment | None:
        """The next experiment among the options (the current configuration first), less the (config, use)
        `tried`, by the longest run of `successes` so far and K; None when no untried candidate is left here and
        no test anywhere."""
        tried_terms = [_pair(config, use.term()) for config, use in tried]
        result = prolog().once("learner:choose_experiment", self.term, [o.term() for o in options], tried_terms,
                               successes, k, Var("E"))
        if result is None:
            return None
        config, use, example, score, how, tested = result["E"].args
        return Experiment(config, Use.of_term(use), example, score, how, tuple(tested))

    def converged(self, options: list[Option]) -> bool:
        """Whether h_s and G agree on every candidate of the options (and none tells the clauses of G apart)."""
        return prolog().once("learner:converged", self.term, [o.term() for o in options]) is not None

    def untested(self, options: list[Option]) -> list[Untested]:
        """The conditions of h_s in no clause of G, each with the reason the candidates of the options could not
        test it."""
        found = prolog().once("learner:untested", self.term, [o.term() for o in options], Var("U"))["U"]
        return [Untested(*u.args) for u in found]
