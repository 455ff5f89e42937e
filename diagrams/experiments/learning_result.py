"""A learning run's result.json as records: the demonstration, each trial, the convergence and the summary.

Each record's to_json is its part of the file and from_json reads it back, so that a run started again in the
same folder replays what it recorded. A trial has fields in the file only as far as it got: the experiment's
(tool, hook, score, selection, tested) once a tool was chosen, the episode's (hook_used, pose, plan, cube_end,
simulated_s) once it ran with that tool, the example once it was labelled positive or negative.
"""

import dataclasses as dc
import itertools

from diagrams.experiments.configurations import Place
from diagrams.experiments.results import from_json, to_json
from diagrams.experiments.version_space import Bounds, Untested
from systems.messages import Term

RESULT_VERSION = 2
EXAMPLE_LABELS = ("positive", "negative")  # a trial's example went into the version space


@dc.dataclass(frozen=True)
class Demonstration:
    tool: str  # perception's id of the teacher's tool
    cube: Place
    outcome: str
    simulated_s: float
    new_action: dict[str, list[str]]  # the new action's pre, add and delete, as text (NewAction.texts)
    example: Term
    bounds: Bounds

    def to_json(self) -> dict:
        return {"tool": self.tool, "cube": self.cube.to_json(), "outcome": self.outcome,
                "simulated_s": self.simulated_s, "new_action": self.new_action, "example": to_json(self.example),
                **self.bounds.to_json()}

    @classmethod
    def from_json(cls, data: dict) -> "Demonstration":
        return cls(data["tool"], Place.from_json(data["cube"]), data["outcome"], data["simulated_s"],
                   data["new_action"], from_json(data["example"]), Bounds.from_json(data))


@dc.dataclass(frozen=True)
class Selection:
    """The experiment a trial carries out: the tool and hook, the candidate's h_s score, how it was chosen
    (exploit, test or beyond_version_space) and the conditions of h_s it tests."""

    tool: str
    hook: str
    score: float
    how: str
    tested: tuple[str, ...]

    def to_json(self) -> dict:
        return {"tool": self.tool, "hook": self.hook, "score": self.score, "selection": self.how,
                "tested": list(self.tested)}

    @classmethod
    def from_json(cls, data: dict) -> "Selection":
        return cls(data["tool"], data["hook"], data["score"], data["selection"], tuple(data["tested"]))


@dc.dataclass(frozen=True)
class Execution:
    """What a trial's episode did with the chosen tool: the hook it placed the tool with, the solver's pose (None
    when position_tool never ran), the actions that ran, where the cube ended (in W) and the simulated time."""

    hook_used: str
    pose: dict | None
    plan: tuple[str, ...]
    cube_end: tuple[float, ...]
    simulated_s: float

    def to_json(self) -> dict:
        return {"hook_used": self.hook_used, "pose": self.pose, "plan": list(self.plan),
                "cube_end": list(self.cube_end), "simulated_s": self.simulated_s}

    @classmethod
    def from_json(cls, data: dict) -> "Execution":
        return cls(data["hook_used"], data["pose"], tuple(data["plan"]), tuple(data["cube_end"]),
                   data["simulated_s"])


@dc.dataclass(frozen=True)
class Trial:
    """One attempt of Algorithm 2, numbered `trial` (its repeats share the number). `label` is positive or
    negative (its example went into the version space), repeat (an execution error: the trial is attempted
    again) or none (no example: no tool was left, or the experiment could not be carried out, even when
    repeated); `outcome` is the episode's; `bounds` are h_s and h_g after the trial."""

    trial: int
    cube: Place
    label: str
    outcome: str
    reason: str
    bounds: Bounds
    selection: Selection | None = None  # None: no tool was left to try
    execution: Execution | None = None  # None: the episode never used the tool
    example: Term | None = None

    @property
    def tool(self) -> str | None:
        return self.selection.tool if self.selection else None

    @property
    def hook(self) -> str | None:
        return self.selection.hook if self.selection else None

    def to_json(self) -> dict:
        data = {"trial": self.trial, "cube": self.cube.to_json(), "tool": None, "hook": None, "label": self.label,
                "outcome": self.outcome, "reason": self.reason, **self.bounds.to_json()}
        for part in (self.selection, self.execution):
            if part is not None:
                data.update(part.to_json())
        if self.example is not None:
            data["example"] = to_json(self.example)
        return data

    @classmethod
    def from_json(cls, data: dict) -> "Trial":
        return cls(data["trial"], Place.from_json(data["cube"]), data["label"], data["outcome"], data["reason"],
                   Bounds.from_json(data), Selection.from_json(data) if "selection" in data else None,
                   Execution.from_json(data) if "hook_used" in data else None,
                   from_json(data["example"]) if "example" in data else None)


@dc.dataclass(frozen=True)
class Convergence:
    """The conditions of h_s that learning never tested, and the experiments that could not be carried out (which
    convergence does not wait for), as text."""

    untested: tuple[Untested, ...]
    not_carried_out: tuple[str, ...]

    def to_json(self) -> dict:
        return {"untested": [u.to_json() for u in self.untested], "not_carried_out": list(self.not_carried_out)}

    @classmethod
    def from_json(cls, data: dict) -> "Convergence":
        return cls(tuple(map(Untested.from_json, data["untested"])), tuple(data["not_carried_out"]))


@dc.dataclass(frozen=True)
class Summary:
    converged: bool
    untested: tuple[Untested, ...] | None  # None until converged
    trials: int  # repeats not counted
    trials_to_convergence: int | None
    examples: int  # the demonstration's among them
    initial_hs_size: int
    final: Bounds
    stopped: str  # why learning stopped before it converged ('' if it did not)

    def to_json(self) -> dict:
        return {"converged": self.converged,
                "untested": None if self.untested is None else [u.to_json() for u in self.untested],
                "trials": self.trials, "trials_to_convergence": self.trials_to_convergence,
                "examples": self.examples, "initial_hs_size": self.initial_hs_size,
                "final_hs_size": self.final.hs_size, "final_hg_size": self.final.hg_size,
                "final_hs": self.final.hs, "final_hg": self.final.hg, "stopped": self.stopped}


@dc.dataclass
class LearningResult:
    """result.json: the run's identity (scenario, seed, settings, RESULT_VERSION), the demonstration, the trials in
    order, and, once learning has ended, its convergence or why it stopped."""

    identity: dict
    demonstration: Demonstration
    trials: list[Trial] = dc.field(default_factory=list)
    converged: Convergence | None = None
    stopped: str = ""

    @property
    def last(self) -> Trial | Demonstration:
        return self.trials[-1] if self.trials else self.demonstration

    @property
    def trial_count(self) -> int:
        """The trials so far, repeats not counted."""
        return sum(t.label != "repeat" for t in self.trials)

    def longest_run(self) -> int:
        """The longest run of consecutive successes among the trials' examples."""
        longest = run = 0
        for trial in (t for t in self.trials if t.label in EXAMPLE_LABELS):
            run = run + 1 if trial.label == "positive" else 0
            longest = max(longest, run)
        return longest

    def trailing_repeats(self) -> int:
        """How often the trial under way has already been repeated: the repeats at the end of the record (a repeat
        keeps the configuration, so they are all of this trial)."""
        return len(list(itertools.takewhile(lambda t: t.label == "repeat", reversed(self.trials))))

    def experiments_labelled(self, labels: tuple[str, ...]) -> list[tuple[Place, str, str]]:
        """(place, tool, hook) of each trial with a tool and one of these labels ("none": it could not be carried
        out, even when repeated)."""
        return [(t.cube, t.tool, t.hook) for t in self.trials if t.label in labels and t.tool]

    @property
    def summary(self) -> Summary:
        last = self.last
        converged = self.converged is not None
        return Summary(converged, self.converged.untested if converged else None, self.trial_count,
                       self.trial_count if converged else None,
                       1 + sum(t.label in EXAMPLE_LABELS for t in self.trials),
                       self.demonstration.bounds.hs_size, last.bounds, self.stopped)

    def to_json(self) -> dict:
        data = {"identity": self.identity, "demonstration": self.demonstration.to_json(),
                "trials": [t.to_json() for t in self.trials], "summary": self.summary.to_json()}
        if self.converged is not None:
            data["converged"] = self.converged.to_json()
        if self.stopped:
            data["stopped"] = self.stopped
        return data

    @classmethod
    def from_json(cls, data: dict) -> "LearningResult":
        converged = data.get("converged")
        return cls(data["identity"], Demonstration.from_json(data["demonstration"]),
                   [Trial.from_json(t) for t in data["trials"]],
                   None if converged is None else Convergence.from_json(converged), data.get("stopped", ""))


def same_run(a: dict, b: dict) -> bool:
    """The same scenario (by content, wherever the file is), seed, settings and result format."""
    keys = ("scenario_sha256", "seed", "settings", "version")
    return all(a.get(k) == b.get(k) for k in keys)
