"""The evaluation page: an evaluation.json (diagrams/experiments/evaluation.py) and the first looks beside it.

At the top, the success rate over all episodes with its interval and the rate over the episodes not proved
impossible (`possible`) with its own; of an evaluation of several models (`models`, a multi-seed learning folder's),
the pooled rates, then each model's. Then each category of episodes that did not succeed with its count (per model,
and pooled) and what it means: the excluded categories with the reason the file gives, decided before anything ran.
Then the outcomes over the cube's depth and the tube's yaw (an inline SVG, a marker per episode and model, linking
to the episode's rows), a table by tool shape, grasp and hook, and the episodes: a row per episode (and model),
with the first look of each that did not succeed.
"""

import re
from pathlib import Path

from diagrams.apps.report.pieces import (
    GRASP_ENDS,
    MISSING,
    data_uri,
    degrees,
    field_value,
    fields,
    grasp_number,
    interval,
    is_interval,
    mm,
    percent,
    words,
)
from diagrams.experiments.evaluation import OUTCOMES, first_look_name
from diagrams.experiments.plots import evaluation_svg

# The top-level fields the page shows in their own places.
SHOWN = {"hypothesis", "scenario", "seed", "episodes", "excluded", "models", "pooled", "counts", "successes",
         "episodes_run", "possible"}
# The episode fields the rows show in their own columns; others get columns of their own.
EPISODE_COLUMNS = {"episode", "layout_seed", "tool", "grasp", "shape", "hook", "cube", "tube_yaw_deg", "zone_yaw_deg",
                   "ways", "outcome", "reason"}
RATE = re.compile(r"(?P<name>\w*?)_?rate(_(?P<over>\w+?))?$")
# The episodes a rate is over, by the name of the field that counts them (the rate's name ends in it).
OVER = {"possible": "episodes not proved impossible"}
# What each outcome of an episode that did not succeed means (diagrams/experiments/evaluation.py).
MEANINGS = {
    "failure": "the model was wrong: the plan ran and the cube stayed, or the model refused where another way "
               "takes the cube out",
    "refused": "no tool satisfied h_g, and no other way took the cube out when tried",
    "error": "the episode could not be carried out (no plan, IK, a lost or dropped tool, the time limit, ...)",
}


def context(directory: Path, evaluation: dict) -> dict:
    several = isinstance(evaluation.get("models"), list)
    models = evaluation["models"] if several else [evaluation]
    overall = evaluation["pooled"] if several else evaluation
    episodes = [e for model in models for e in model.get("episodes", [])]
    extra_columns = list(dict.fromkeys(k for e in episodes for k in e if k not in EPISODE_COLUMNS))
    rows = [episode_row(directory, episode, m if several else None, model.get("hypothesis"), extra_columns)
            for episode, m, model in by_episode(models)]
    rates = rate_lines(overall)
    return {
        "title": " · ".join(str(part) for part in ("Evaluation", evaluation.get("hypothesis"),
                                                   evaluation.get("scenario"),
                                                   f"seed {evaluation['seed']}" if "seed" in evaluation else None)
                            if part),
        "headline": headline(rates[0], len(models), len({e["episode"] for e, _, _ in by_episode(models)}))
        if rates and several else rates[0] if rates else f"{len(rows)} episodes",
        "rates": rates[1:],
        "models": [model_row(model) for model in models] if several else [],
        "categories": categories(models, overall, several),
        "labels": [model.get("hypothesis", f"model {m}") for m, model in enumerate(models)] if several else [],
        "plot": evaluation_svg(episodes) if episodes else None,
        "by_tool": by_tool(episodes),
        "several": len(models) if several else 0,
        "columns": [words(c) for c in extra_columns],
        "episodes": rows,
        "facts": fields({k: v for k, v in evaluation.items() if k not in SHOWN and not RATE.match(k)
                         and not k.endswith("wilson95")}),
    }


def headline(rate: str, models: int, layouts: int) -> str:
    """The pooled rate's line of an evaluation of several models."""
    return f"{models} models × the same {layouts} layouts, pooled: {rate[0].lower()}{rate[1:]}"


def by_episode(models: list[dict]) -> list[tuple[dict, int, dict]]:
    """Each model's row of each episode, the episodes in order, the models in order within each."""
    rows = [(e, m, model) for m, model in enumerate(models) for e in model.get("episodes", [])]
    return sorted(rows, key=lambda row: (row[0].get("episode", 0), row[1]))


def rate_lines(values: dict) -> list[str]:
    """A line per rate of `values` (a field named ..._rate or ..._rate_OVER, OVER the field with the count of the
    episodes it is over, with its ..._wilson95 interval), the headline's (success_rate, over all episodes) first."""
    lines = []
    for key, rate in values.items():
        match = RATE.match(key)
        if not match or not isinstance(rate, int | float):
            continue
        over = match.group("over")
        count = values.get(over) if over else values.get("episodes_run")
        what = words(match.group("name") or "success")
        line = f"{what.capitalize()} rate"
        if over:
            line += f" over the {count} {OVER.get(over, f'{words(over)} episodes')}" if isinstance(count, int) \
                else f" ({words(over)})"
        elif isinstance(count, int):
            line += f" over all {count} episodes"
        line += f": {rate_text(values, key, count)}"
        lines.append((0 if key == "success_rate" else 1, line))
    return [line for _, line in sorted(lines, key=lambda pair: pair[0])]


def rate_text(values: dict, key: str, count) -> str:
    """A rate in per cent, with its successes of its episodes and its Wilson interval when the file gives them."""
    text = percent(values[key])
    successes = values.get("successes")
    if isinstance(successes, int) and isinstance(count, int) and key.startswith("success_rate"):
        text += f", {successes} of {count}"
    bounds = values.get(f"{key}_wilson95")
    return text + (f" (Wilson 95 % interval {interval(bounds)})" if is_interval(bounds) else "")


def model_row(model: dict) -> dict:
    counts = model.get("counts", {})
    return {"label": model.get("hypothesis", ""),
            "all": rate_text(model, "success_rate", model.get("episodes_run")) if "success_rate" in model
            else MISSING,
            "possible": rate_text(model, "success_rate_possible", model.get("possible"))
            if "success_rate_possible" in model else MISSING,
            "outcomes": ", ".join(f"{words(o)} {n}" for o, n in counts.items() if n)}


def categories(models: list[dict], overall: dict, several: bool) -> list[dict]:
    """Each category of episodes that did not succeed and had some, and every excluded category (none in it says
    that no layout was proved impossible): its name, count per model and over all, what it means or why its
    episodes are excluded, and the episodes in it."""
    excluded = {item["category"]: item.get("reason", "") for item in overall.get("excluded", [])
                if isinstance(item, dict) and item.get("category")}
    counts = overall.get("counts", {})
    names = [o for o in dict.fromkeys([*OUTCOMES, *counts]) if o != "success" and (counts.get(o) or o in excluded)]
    return [{"name": name, "excluded": name in excluded,
             "meaning": excluded.get(name) or MEANINGS.get(name, ""),
             "count": counts.get(name, 0),
             "per_model": [model.get("counts", {}).get(name, 0) for model in models] if several else [],
             "episodes": list(dict.fromkeys(e["episode"] for model in models for e in model.get("episodes", [])
                                            if e.get("outcome") == name and "episode" in e))}
            for name in names]


def hook_number(episode: dict) -> str | None:
    """The hook's name on its tool (hook_N, as perception numbers a tool's hooks), from the episode's hook id."""
    hook, tool = episode.get("hook"), episode.get("tool")
    if not hook:
        return None
    return hook.removeprefix(f"{tool}_") if tool else hook


def held_by(episode: dict) -> str:
    """The end of the tool the hand held: 'front end (1)'."""
    number = grasp_number(episode.get("grasp"))
    return MISSING if number is None else f"{GRASP_ENDS[number]} end ({number})"


def by_tool(episodes: list[dict]) -> list[dict]:
    """Per tool shape, grasp and hook the episodes that chose it and those of them that succeeded; the episodes
    where no tool was chosen last."""
    groups: dict[tuple, list[dict]] = {}
    for e in episodes:
        key = (e.get("shape") or (e.get("tool") and "shape unknown"), held_by(e), hook_number(e))
        groups.setdefault(key, []).append(e)
    rows = [{"shape": shape or "no tool chosen", "held_by": grasp, "hook": hook or MISSING, "tried": len(group),
             "succeeded": sum(e.get("outcome") == "success" for e in group),
             "outcomes": ", ".join(f"{words(o)} {sum(e.get('outcome') == o for e in group)}"
                                   for o in dict.fromkeys(e.get("outcome") for e in group) if o)}
            for (shape, grasp, hook), group in groups.items()]
    return sorted(rows, key=lambda r: (r["shape"] == "no tool chosen", r["shape"], r["held_by"], r["hook"]))


def episode_row(directory: Path, episode: dict, model: int | None, label: str | None,
                extra_columns: list[str]) -> dict:
    cube = episode.get("cube") if isinstance(episode.get("cube"), dict) else {}
    number = episode.get("episode")
    look = directory / first_look_name(number, model) if isinstance(number, int) else None
    uri = data_uri(look) if look is not None else None
    return {"id": f"episode_{number}", "number": number if number is not None else MISSING,
            "first": model is None or model == 0, "model": label,
            "layout_seed": episode.get("layout_seed", MISSING),
            "tool": episode.get("tool") or MISSING, "shape": episode.get("shape"),
            "held_by": held_by(episode), "hook": hook_number(episode) or MISSING,
            "side": cube.get("side") or (episode["cube"] if isinstance(episode.get("cube"), str) else MISSING),
            "depth": mm(cube.get("depth", episode.get("depth"))),
            "yaw": degrees(episode.get("tube_yaw_deg", episode.get("zone_yaw_deg"))),
            "ways": episode.get("ways", MISSING),
            "outcome": episode.get("outcome", ""), "reason": episode.get("reason", ""),
            "look": {"src": uri, "href": look.name, "alt": f"episode {number}: the first look, marked"
                     + (f" ({label}'s choice)" if label and model is not None else "")} if uri else None,
            "more": [field_value(c, episode.get(c)) for c in extra_columns]}
