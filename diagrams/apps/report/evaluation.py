"""The evaluation page: an evaluation.json (diagrams/experiments/evaluation.py) and the first looks beside it.

At the top, the success rate over all episodes with its interval, every other rate the file gives (over the
workable episodes, per seed, pooled) with its own, and each category of episodes that did not succeed with its
count and its reason (the file's `excluded`, when it lists them; else the outcomes of the episodes). Then the
outcomes over the cube's depth and the tube's yaw (an inline SVG, a marker per episode linking to its row), a
table by tool shape and hook, and a row per episode, with the first look of each that did not succeed.
"""

import re
from pathlib import Path

from diagrams.apps.report.pieces import (
    MISSING,
    data_uri,
    degrees,
    field_value,
    fields,
    interval,
    is_interval,
    mm,
    percent,
    table,
    words,
)
from diagrams.experiments.evaluation import first_look_name
from diagrams.experiments.plots import evaluation_svg

# The top-level fields the page shows in their own places.
SHOWN = {"hypothesis", "scenario", "seed", "episodes", "excluded", "seeds", "pooled"}
# The episode fields the rows show in their own columns; others get columns of their own.
EPISODE_COLUMNS = {"episode", "layout_seed", "tool", "shape", "hook", "cube", "tube_yaw_deg", "zone_yaw_deg", "outcome",
                   "reason"}
RATE = re.compile(r"(?P<name>\w*?)_?rate(_(?P<over>\w+?))?$")


def context(directory: Path, evaluation: dict) -> dict:
    episodes = evaluation.get("episodes", [])
    rates = rate_lines(evaluation, len(episodes))
    extra_columns = list(dict.fromkeys(k for e in episodes for k in e if k not in EPISODE_COLUMNS))
    return {
        "title": " · ".join(str(part) for part in ("Evaluation", evaluation.get("task"), evaluation.get("hypothesis"),
                                                   evaluation.get("scenario"),
                                                   f"seed {evaluation['seed']}" if "seed" in evaluation else None)
                            if part),
        "headline": rates[0] if rates else f"{len(episodes)} episodes",
        "rates": rates[1:],
        "excluded": excluded(evaluation, episodes),
        "seeds": table(evaluation["seeds"]) if isinstance(evaluation.get("seeds"), list) and evaluation["seeds"]
        else None,
        "pooled": rate_lines(evaluation["pooled"], None) if isinstance(evaluation.get("pooled"), dict) else [],
        "plot": evaluation_svg(episodes) if episodes else None,
        "by_tool": by_tool(episodes),
        "columns": [words(c) for c in extra_columns],
        "episodes": [episode_row(directory, e, extra_columns) for e in episodes],
        "facts": fields({k: v for k, v in evaluation.items() if k not in SHOWN and not RATE.match(k)
                         and not k.endswith("wilson95") and not isinstance(v, list)
                         and k not in counted(evaluation)}),
    }


def counted(evaluation: dict) -> set[str]:
    """The count fields that the rates and categories show: successes, an outcome's count, a rate's episodes."""
    outcomes = {e.get("outcome") for e in evaluation.get("episodes", [])}
    return {k for k, v in evaluation.items() if isinstance(v, int) and not isinstance(v, bool)
            and (k in ("successes", "failures", "errors") or k in outcomes
                 or f"success_rate_{k}" in evaluation)}


def rate_lines(values: dict, episodes: int | None) -> list[str]:
    """A line per rate of `values` (a field named ..._rate or ..._rate_OVER, with its ..._wilson95 interval),
    the headline's (success_rate) first."""
    lines = []
    for key, rate in values.items():
        match = RATE.match(key)
        if not match or not isinstance(rate, int | float):
            continue
        over = match.group("over")
        bounds = values.get(f"{key}_wilson95")
        successes = values.get("successes")
        count = values.get(over) if over else (episodes if episodes is not None else values.get("episodes"))
        what = words(match.group("name") or "success")
        line = f"{what.capitalize()} rate"
        if over:
            line += f" over the {count} {words(over)} episodes" if isinstance(count, int) else f" ({words(over)})"
        elif isinstance(count, int):
            line += f" over all {count} episodes"
        line += f": {percent(rate)}"
        if isinstance(successes, int) and isinstance(count, int) and what == "success":
            line += f", {successes} of {count}"
        if is_interval(bounds):
            line += f" (Wilson 95 % interval {interval(bounds)})"
        lines.append((0 if key == "success_rate" else 1, line))
    return [line for _, line in sorted(lines, key=lambda pair: pair[0])]


def excluded(evaluation: dict, episodes: list[dict]) -> list[dict]:
    """Each category of episodes that did not succeed: its name, count, reason (when the file gives one) and
    episodes."""
    listed = evaluation.get("excluded")
    if isinstance(listed, dict):
        listed = [{"category": k, **(v if isinstance(v, dict) else {"count": v})} for k, v in listed.items()]
    if isinstance(listed, list) and listed:
        categories = []
        for item in listed:
            if not isinstance(item, dict):
                continue
            name = next((item[k] for k in ("category", "outcome", "name") if item.get(k)), "")
            members = [e["episode"] for e in episodes if e.get("outcome") == name and "episode" in e]
            categories.append({"name": words(name), "count": item.get("count", len(members)),
                               "reason": item.get("reason", ""), "episodes": members})
        return categories
    outcomes = dict.fromkeys(e.get("outcome") for e in episodes if e.get("outcome") != "success")
    return [{"name": words(o), "count": sum(e.get("outcome") == o for e in episodes), "reason": "",
             "episodes": [e["episode"] for e in episodes if e.get("outcome") == o and "episode" in e]}
            for o in outcomes if o]


def hook_number(episode: dict) -> str | None:
    """The hook's name on its tool (hook_N, as perception numbers a tool's hooks), from the episode's hook id."""
    hook, tool = episode.get("hook"), episode.get("tool")
    if not hook:
        return None
    return hook.removeprefix(f"{tool}_") if tool else hook


def by_tool(episodes: list[dict]) -> list[dict]:
    """Per tool shape and hook the episodes that chose it and those of them that succeeded; the episodes where no
    tool was chosen last."""
    groups: dict[tuple, list[dict]] = {}
    for e in episodes:
        key = (e.get("shape") or (e.get("tool") and "shape unknown"), hook_number(e))
        groups.setdefault(key, []).append(e)
    rows = [{"shape": shape or "no tool chosen", "hook": hook or MISSING, "tried": len(group),
             "succeeded": sum(e.get("outcome") == "success" for e in group),
             "outcomes": ", ".join(f"{words(o)} {sum(e.get('outcome') == o for e in group)}"
                                   for o in dict.fromkeys(e.get("outcome") for e in group) if o)}
            for (shape, hook), group in groups.items()]
    return sorted(rows, key=lambda r: (r["shape"] == "no tool chosen", r["shape"], r["hook"]))


def episode_row(directory: Path, episode: dict, extra_columns: list[str]) -> dict:
    cube = episode.get("cube") if isinstance(episode.get("cube"), dict) else {}
    number = episode.get("episode")
    look = directory / first_look_name(number) if isinstance(number, int) else None
    uri = data_uri(look) if look is not None else None
    return {"id": f"episode_{number}", "number": number if number is not None else MISSING,
            "layout_seed": episode.get("layout_seed", MISSING),
            "tool": episode.get("tool") or MISSING, "shape": episode.get("shape"),
            "hook": hook_number(episode) or MISSING,
            "side": cube.get("side") or (episode["cube"] if isinstance(episode.get("cube"), str) else MISSING),
            "depth": mm(cube.get("depth", episode.get("depth"))),
            "yaw": degrees(episode.get("tube_yaw_deg", episode.get("zone_yaw_deg"))),
            "outcome": episode.get("outcome", ""), "reason": episode.get("reason", ""),
            "look": {"src": uri, "href": look.name, "alt": f"episode {number}: the first look, marked"}
            if uri else None,
            "more": [field_value(c, episode.get(c)) for c in extra_columns]}
