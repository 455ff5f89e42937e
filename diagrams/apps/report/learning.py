"""The learning page: a learning run's result.json (diagrams/experiments/learning.py) and the files beside it.

At the top, the outcome in one line (converged or not, after how many trials, what was not carried out), the
final h_g and h_s as Prolog and the learning curve; then the version space over the trials (the literals that
left h_s and entered h_g, and the example that did it); then each attempt: what the robot saw when it chose
(NAME_selection.png), the tool, hook and grasp chosen, the solver's pose in the tube's frame, the plan, the outcome
and its reason, and its Meshcat replay (NAME.html) when the run was recorded; last, the literals of h_s that
learning never tested, each with why.
"""

import math
from pathlib import Path

from diagrams.apps.report.pieces import (
    ReportError,
    changes,
    clause_literals,
    clauses,
    data_uri,
    degrees,
    fields,
    grasp_number,
    grasp_text,
    hypothesis_clauses,
    literals,
    mm,
    seconds,
    words,
)
from diagrams.experiments.learning import DEMONSTRATION, attempt_name

# The trial fields the page shows in their own places; any other is listed under the attempt.
SHOWN = {"trial", "cube", "tool", "hook", "hook_used", "grasp", "grasp_used", "score", "selection", "tested", "pose",
         "outcome", "reason", "plan", "cube_end", "simulated_s", "label", "example", "hs", "hg", "g", "hs_size",
         "hg_size"}
# What the learner's words for why a literal of h_s was never tested mean (prolog/learner.pl, converged/3).
UNTESTED_REASONS = {
    "no_candidate_violates": "every tool and cube place at hand satisfies it, so no experiment could test it",
    "violating_it_also_violates_hg": "the tools at hand that violate it also violate h_g, so trying them tells "
                                     "nothing about it",
}
SELECTIONS = {  # prolog/learner.pl, choose_experiment/6
    "exploit": "the paper's selection: all of h_g, most of h_s",
    "test": "a test of the version space: it satisfies h_g but not all of h_s",
    "beyond_version_space": "beyond the version space: no untried tool here satisfies h_g, so the one that "
                            "covers most of h_s",
}


def attempts(result: dict) -> list[tuple[str, dict]]:
    """Each trial record with the name of its files in DIR (repeats of a trial are numbered)."""
    named, seen = [], {}
    for trial in result.get("trials", []):
        number = trial.get("trial", 0)
        named.append((attempt_name(number, seen.get(number, 0)), trial))
        seen[number] = seen.get(number, 0) + 1
    return named


def context(directory: Path, result: dict) -> dict:
    identity, summary = result.get("identity", {}), result.get("summary", {})
    demonstration = result.get("demonstration")
    if demonstration is None:
        raise ReportError(f"{directory / 'result.json'} has no demonstration: it is not a learning result")
    named = attempts(result)
    last = named[-1][1] if named else demonstration
    final_hg = hypothesis_clauses(summary, "final_hg", "final_g") or hypothesis_clauses(last)
    final_hs = clauses(summary.get("final_hs")) or clauses(last.get("hs"))
    return {
        "title": " · ".join(part for part in ("Learning", task_of(result), identity.get("scenario"),
                                              seed_text(identity.get("seed"))) if part),
        "outcome": outcome_line(result),
        "skipped": not_carried_out(result),
        "final_hg": final_hg, "final_hs": final_hs,
        "hypothesis_file": "hypothesis.pl" if (directory / "hypothesis.pl").exists() else None,
        "settings": fields(identity.get("settings", {})),
        "identity": fields(identity, leave_out=("scenario", "seed", "settings", "task")),
        "curve": data_uri(directory / "learning_curve.png"),
        "version_space": version_space_rows(demonstration, named),
        "demonstration": demonstration_card(directory, demonstration),
        "trials": [trial_card(directory, name, trial, place_of(demonstration)) for name, trial in named],
        "untested": untested(result),
        "summary": fields(summary, leave_out=("converged", "converged_except", "final_hs", "final_hg", "final_g",
                                              "untested", "not_carried_out", "stopped", "trials",
                                              "trials_to_convergence", "examples", "initial_hs_size",
                                              "final_hs_size", "final_hg_size")),
    }


def task_of(result: dict) -> str | None:
    task = result.get("task", result.get("identity", {}).get("task"))
    return f"task {task}" if task else None


def seed_text(seed) -> str | None:
    return None if seed is None else f"seed {seed}"


def convergence(result: dict) -> tuple[str, dict]:
    """How learning ended: 'converged' (h_s and G agree on every candidate at hand), 'converged_except' (on all but
    the experiments that could not be carried out, which counts as not converged) or '' (it did not converge),
    with the file's record of it (the untested literals and the experiments not carried out)."""
    for key in ("converged", "converged_except"):
        if isinstance(result.get(key), dict):
            return key, result[key]
    return "", {}


def plural(count: int, word: str) -> str:
    return f"{count} {word}{'' if count == 1 else 's'}"


def outcome_line(result: dict) -> str:
    summary, trials = result.get("summary", {}), result.get("trials", [])
    count = summary.get("trials", sum(t.get("label") != "repeat" for t in trials))
    repeats = sum(t.get("label") == "repeat" for t in trials)
    state, _ = convergence(result)
    skipped = not_carried_out(result)
    if state == "converged":
        line = f"Converged after {plural(summary.get('trials_to_convergence', count), 'trial')}"
    elif state == "converged_except":
        line = (f"Converged after {plural(count, 'trial')} except for {plural(len(skipped), 'experiment')} that "
                f"could not be carried out, which counts as not converged")
    else:
        line = f"Did not converge in {plural(count, 'trial')}"
        if summary.get("stopped"):
            line += f": {summary['stopped']}"
    examples = summary.get("examples")
    more = [f"{examples} examples, the demonstration's included" if examples is not None else None,
            f"{plural(repeats, 'repeat')} after an execution error" if repeats else None]
    more = [m for m in more if m]
    return line + (f" ({'; '.join(more)})" if more else "") + "."


def not_carried_out(result: dict) -> list[str]:
    _, details = convergence(result)
    return [text for text in details.get("not_carried_out") or [] if isinstance(text, str)]


def untested(result: dict) -> list[dict]:
    _, details = convergence(result)
    return untested_literals(details.get("untested"))


def untested_literals(items) -> list[dict]:
    """Each literal of h_s that learning never tested (a result's `untested`), with its reason in words and what
    the reason means."""
    return [{"literal": item.get("literal", ""), "reason": words(item.get("reason", "")),
             "why": UNTESTED_REASONS.get(item.get("reason"), "")} for item in items or [] if isinstance(item, dict)]


def example_text(trial: dict) -> str:
    """The use an example is of: the tool, which end the hand held, the hook, and the cube's place."""
    tool, hook = trial.get("tool"), trial.get("hook_used") or trial.get("hook")
    grasp = grasp_text(trial.get("grasp_used") or trial.get("grasp"))
    use = " ".join(part for part in (tool, f"by {grasp}" if grasp else None, f"with {hook}" if hook else None) if part)
    return ", ".join(part for part in (use, cube_text(trial.get("cube", {}))) if part)


def cube_text(cube: dict) -> str:
    if not cube:
        return ""
    depth = cube.get("depth")
    return f"cube {cube.get('side', '')} {mm(depth)} deep".replace("  ", " ") if depth is not None \
        else f"cube {cube.get('side', '')}"


def version_space_rows(demonstration: dict, named: list[tuple[str, dict]]) -> list[dict]:
    """Per attempt, the literals that left and entered h_s and h_g, and the example that did it."""
    rows = [{"name": DEMONSTRATION, "number": "0", "label": "demonstration", "example": example_text(demonstration),
             "hs_in": clause_literals(demonstration.get("hs")), "hs_out": [],
             "g": g_change(None, demonstration), "sizes": sizes(None, demonstration)}]
    previous = demonstration
    for name, trial in named:
        hs_in, hs_out = changes(clause_literals(previous.get("hs")), clause_literals(trial.get("hs")))
        rows.append({"name": name, "number": trial_number(name, trial), "label": trial.get("label", ""),
                     "example": example_text(trial) if trial.get("label") in ("positive", "negative") else "",
                     "reason": trial.get("reason", ""), "hs_in": hs_in, "hs_out": hs_out,
                     "g": g_change(previous, trial), "sizes": sizes(previous, trial)})
        previous = trial
    return rows


def g_change(previous: dict | None, current: dict) -> dict:
    """G after an attempt: each of its clauses as its literals, each marked whether it entered (no clause of G held
    it before), and the literals that left (no clause holds them now); `changed` whether G is not what it was."""
    before = hypothesis_clauses(previous) if previous is not None else []
    after = hypothesis_clauses(current)
    held = clause_literals(before)
    now = clause_literals(after)
    return {"changed": previous is None or [" ".join(c.split()) for c in before] != [" ".join(c.split())
                                                                                     for c in after],
            "clauses": [[(literal, literal not in held) for literal in literals(text)] for text in after],
            "left": [literal for literal in held if literal not in now]}


def sizes(previous: dict | None, current: dict) -> list[str]:
    """|h_s| and |h_g| after the attempt (from what they were before it), and how many clauses G holds when it holds
    more than one."""
    records = [r for r in (previous, current) if r is not None]

    def change(count):
        return " → ".join(str(count(record)) for record in records)

    lines = [f"|h_s| {change(lambda r: r['hs_size'])}", f"|h_g| {change(lambda r: r['hg_size'])}"]
    if any(len(hypothesis_clauses(r)) > 1 for r in records):
        lines.append(f"G: {change(lambda r: len(hypothesis_clauses(r)))} clauses")
    return lines


def trial_number(name: str, trial: dict) -> str:
    first = attempt_name(trial.get("trial", 0))
    number = str(trial.get("trial", ""))
    return number + (f" ({words(name.removeprefix(first + '_'))})" if name != first else "")


def look(directory: Path, name: str) -> dict | None:
    picture = directory / f"{name}_selection.png"
    uri = data_uri(picture)
    return {"src": uri, "href": picture.name, "alt": f"{name}: the first look, marked"} if uri else None


def replay(directory: Path, name: str) -> str | None:
    return f"{name}.html" if (directory / f"{name}.html").exists() else None


def demonstration_card(directory: Path, demonstration: dict) -> dict:
    action = demonstration.get("new_action") or {}
    return {"name": DEMONSTRATION, "tool": demonstration.get("tool"), "grasp": grasp_text(demonstration.get("grasp")),
            "hook": demonstration.get("hook"), "cube": cube_text(demonstration.get("cube", {})),
            "outcome": demonstration.get("outcome", ""), "simulated": seconds(demonstration.get("simulated_s"))
            if demonstration.get("simulated_s") is not None else None,
            "look": look(directory, DEMONSTRATION), "replay": replay(directory, DEMONSTRATION),
            "action": [(words(part), action[part]) for part in ("pre", "add", "delete") if action.get(part)]}


def trial_card(directory: Path, name: str, trial: dict, place: str = "tube") -> dict:
    selection = trial.get("selection")
    hook, used = trial.get("hook"), trial.get("hook_used")
    grasp, grasp_used = grasp_number(trial.get("grasp")), grasp_number(trial.get("grasp_used"))
    return {
        "name": name, "number": trial_number(name, trial), "outcome": trial.get("outcome", ""),
        "label": trial.get("label", ""), "reason": trial.get("reason", ""),
        "cube": cube_text(trial.get("cube", {})), "tool": trial.get("tool"), "hook": hook,
        "hook_used": used if used and used != hook else None, "grasp": grasp_text(grasp),
        "grasp_used": grasp_text(grasp_used) if grasp_used is not None and grasp_used != grasp else None,
        "selection": SELECTIONS.get(selection, words(selection)) if selection else None,
        "score": trial.get("score"), "tested": trial.get("tested") or [],
        "pose": pose(trial.get("pose"), place), "plan": trial.get("plan") or [],
        "simulated": seconds(trial.get("simulated_s")) if trial.get("simulated_s") is not None else None,
        "look": look(directory, name), "replay": replay(directory, name),
        "more": fields({k: v for k, v in trial.items() if k not in SHOWN}),
    }


def place_of(demonstration: dict) -> str:
    """The task's place the tool pose is relative to (the tube, or the reach task's zone): the last object of the
    demonstration's example's head, tool_pose(Handle, Hook, Cube, Place); the tube when the result has none."""
    example = demonstration.get("example")
    head = example.get("a", [None])[0] if isinstance(example, dict) else None
    args = head.get("a") if isinstance(head, dict) else None
    return args[3] if isinstance(args, list) and len(args) == 4 and isinstance(args[3], str) else "tube"


def pose(record, place: str = "tube") -> dict | None:
    """The solver's pose as the page shows it: the held tool's frame in the frame of the task's `place` (the
    result's tool_pose_in_tube, whatever the place) when the result has it, else in the world's; what was dropped
    to solve it, or why there is none."""
    if not record:
        return None
    shown = {"solved": bool(record.get("solved")), "reason": record.get("reason", ""),
             "dropped": record.get("dropped") or [], "frame": None, "x": None, "y": None, "yaw": None}
    in_place, in_world = record.get("tool_pose_in_tube"), record.get("tool_pose")
    if in_place:
        shown.update(frame=place, x=mm(in_place[0]), y=mm(in_place[1], signed=True))
    elif in_world:
        shown.update(frame="world", x=mm(in_world[0]), y=mm(in_world[1], signed=True),
                     yaw=degrees(math.degrees(in_world[2])) if len(in_world) > 2 else None)
    return shown
