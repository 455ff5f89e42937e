"""A learning run's result.json as records: the demonstration, each trial, the convergence and the summary.

Each record's to_json is its part of the file and from_json reads it back, so that a run started again in the
same folder replays what it recorded. A trial has fields in the file only as far as it got: the experiment's
(tool, grasp, hook, score, selection, tested) once a tool was chosen, the episode's (grasp_used, hook_used, pose,
plan, cube_end, simulated_s) once it ran with that tool, the example once it was labelled positive or negative. A
grasp is the tool's handle object of the end the hand takes (prolog/world.pl's <tool>_grasp_<k>).
"""

import dataclasses as dc
import itertools

from diagrams.experiments.configurations import Place
from diagrams.experiments.results import from_json, to_json
from diagrams.experiments.version_space import Bounds, Untested, Use
from systems.messages import Term

RESULT_VERSION = 3
EXAMPLE_LABELS = ("positive", "negative")  # a trial's example went into the version space


@dc.dataclass(frozen=True)
class Demonstration:
    use: Use  # perception's id of the teacher's tool, the grasp the teacher held it in, the hook it placed
    cube: Place
    outcome: str
    simulated_s: float
    new_action: dict[str, list[str]]  # the new action's pre, add and delete, as text (NewAction.texts)
    example: Term
    bounds: Bounds

    def to_json(self) -> dict:
        return {"tool": self.use.tool, "grasp": self.use.handle, "hook": self.use.hook, "cube": self.cube.to_json(),
                "outcome": self.outcome, "simulated_s": self.simulated_s, "new_action": self.new_action,
                "example": to_json(self.example), **self.bounds.to_json()}

    @classmethod
    def from_json(cls, data: dict) -> "Demonstration":
        return cls(Use(data["tool"], data["grasp"], data["hook"]), Place.from_json(data["cube"]), data["outcome"],
                   data["simulated_s"], data["new_action"], from_json(data["example"]), Bounds.from_json(data))


@dc.dataclass(frozen=True)
class Selection:
    """The experiment a trial carries out: the use (tool, grasp, hook), the candidate's h_s score, how it was
    chosen (exploit, test or beyond_version_space) and the conditions of h_s it tests."""

    use: Use
    score: float
    how: str
    tested: tuple[str, ...]

    def to_json(self) -> dict:
        return {"tool": self.use.tool, "grasp": self.use.handle, "hook": self.use.hook, "score": self.score,
                "selection": self.how, "tested": list(self.tested)}

    @classmethod
    def from_json(cls, data: dict) -> "Selection":
        return cls(Use(data["tool"], data["grasp"], data["hook"]), data["score"], data["selection"],
                   tuple(data["tested"]))


@dc.dataclass(frozen=True)
class Execution:
    """What a trial's episode did with the chosen tool: the grasp it took the tool in and the hook it placed it
    with (the use of the example), the solver's pose (None when position_tool never ran), the actions that ran,
    where the cube ended (in W) and the simulated time."""

    used: Use
    pose: dict | None
    plan: tuple[str, ...]
    cube_end: tuple[float, ...]
    simulated_s: float

    def to_json(self) -> dict:
        return {"grasp_used": self.used.handle, "hook_used": self.used.hook, "pose": self.pose,
                "plan": list(self.plan), "cube_end": list(self.cube_end), "simulated_s": self.simulated_s}

    @classmethod
    def from_json(cls, data: dict) -> "Execution":
        return cls(Use(data["tool"], data["grasp_used"], data["hook_used"]), data["pose"], tuple(data["plan"]),
                   tuple(data["cube_end"]), data["simulated_s"])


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
    def use(self) -> Use | None:
        return self.selection.use if self.selection else None

    @property
    def tool(self) -> str | None:
        return self.selection.use.tool if self.selection else None

    def to_json(self) -> dict:
        data = {"trial": self.trial, "cube": self.cube.to_json(), "tool": None, "grasp": None, "hook": None,
                "label": self.label, "outcome": self.outcome, "reason": self.reason, **self.bounds.to_json()}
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
    """Why learning ended with nothing left to test: the conditions of h_s that learning never tested (the reasons
    found over every candidate at hand), and the experiments that could not be carried out, as text. With none of
    those, h_s and G agree on every candidate at hand: learning converged. With some, they agree only on the
    candidates that could be tried: converged except for these, which counts as not converged."""

    untested: tuple[Untested, ...]
    not_carried_out: tuple[str, ...]

    @property
    def complete(self) -> bool:
        return not self.not_carried_out

    def to_json(self) -> dict:
        return {"untested": [u.to_json() for u in self.untested], "not_carried_out": list(self.not_carried_out)}

    @classmethod
    def from_json(cls, data: dict) -> "Convergence":
        return cls(tuple(map(Untested.from_json, data["untested"])), tuple(data["not_carried_out"]))


@dc.dataclass(frozen=True)
class Summary:
    converged: bool  # h_s and G agree on every candidate at hand, none left out
    untested: tuple[Untested, ...] | None  # None until learning ended with nothing left to test
    not_carried_out: tuple[str, ...] | None  # likewise: the candidates convergence left out (converged_except)
    trials: int  # repeats not counted
    trials_to_convergence: int | None
    examples: int  # the demonstration's among them
    initial_hs_size: int
    final: Bounds
    stopped: str  # why learning stopped before it converged ('' if it did not)

    def to_json(self) -> dict:
        return {"converged": self.converged,
                "converged_except": None if not self.not_carried_out else list(self.not_carried_out),
                "untested": None if self.untested is None else [u.to_json() for u in self.untested],
                "not_carried_out": None if self.not_carried_out is None else list(self.not_carried_out),
                "trials": self.trials, "trials_to_convergence": self.trials_to_convergence,
                "examples": self.examples, "initial_hs_size": self.initial_hs_size,
                "final_hs_size": self.final.hs_size, "final_hg_size": self.final.hg_size,
                "final_hs": self.final.hs, "final_hg": self.final.hg, "final_g": list(self.final.g),
                "stopped": self.stopped}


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

    def experiments_labelled(self, labels: tuple[str, ...]) -> list[tuple[Place, Use]]:
        """(place, use) of each trial with a tool and one of these labels ("none": it could not be carried out,
        even when repeated)."""
        return [(t.cube, t.use) for t in self.trials if t.label in labels and t.use]

    @property
    def summary(self) -> Summary:
        last, ended = self.last, self.converged
        converged = ended is not None and ended.complete
        return Summary(converged, ended.untested if ended else None, ended.not_carried_out if ended else None,
                       self.trial_count, self.trial_count if converged else None,
                       1 + sum(t.label in EXAMPLE_LABELS for t in self.trials),
                       self.demonstration.bounds.hs_size, last.bounds, self.stopped)

    def to_json(self) -> dict:
        data = {"identity": self.identity, "demonstration": self.demonstration.to_json(),
                "trials": [t.to_json() for t in self.trials], "summary": self.summary.to_json()}
        if self.converged is not None:
            data["converged" if self.converged.complete else "converged_except"] = self.converged.to_json()
        if self.stopped:
            data["stopped"] = self.stopped
        return data

    @classmethod
    def from_json(cls, data: dict) -> "LearningResult":
        converged = data.get("converged") or data.get("converged_except")
        return cls(data["identity"], Demonstration.from_json(data["demonstration"]),
                   [Trial.from_json(t) for t in data["trials"]],
                   None if converged is None else Convergence.from_json(converged), data.get("stopped", ""))


def same_run(a: dict, b: dict) -> bool:
    """The same scenario (by content, wherever the file is), seed, settings and result format."""
    keys = ("scenario_sha256", "seed", "settings", "version")
    return all(a.get(k) == b.get(k) for k in keys)
