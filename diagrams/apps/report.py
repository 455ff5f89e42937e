"""The report page of a run, DIR/report.html: what the robot saw, chose and learned, trial by trial.

The page is one self-contained HTML file: its images are embedded as data URIs, it has no script and loads
nothing from the network; its only links are relative ones to files beside it (Meshcat replays, full-size
images, the seeds' own pages). `write_report(DIR)` builds it from what DIR holds, whichever run made it:

A learning run (`tooluse learn`, diagrams/experiments/learning.py; the file's records in learning_result.py)
  result.json            `identity`, `demonstration`, `trials` (one record per attempt, repeats included) and
                         `summary`. Each trial's row shows its configuration (`cube`), the tool and the hook
                         chosen (`tool`, `hook`, `selection`, `score`) beside NAME_selection.png, the solver's
                         pose (`pose`), the outcome (`outcome`, `label`, `reason`, `plan`), and h_s and h_g after
                         the trial (`hs`, `hg`, as Prolog text) as a diff against the attempt before: literals
                         removed from h_s and added to h_g are highlighted. Fields the page does not know are
                         listed under the row as they are, so a result with more fields still renders whole.
  NAME_selection.png     the global camera's image of the attempt's first look, marked with what perception
                         reported (diagrams/experiments/overlay.py); NAME is learning.attempt_name.
  NAME.html              the attempt's Meshcat replay, when the run was recorded (--record).
  learning_curve.png, hypothesis.pl
                         below the rows, with the links to the replays.

An evaluation (`tooluse evaluate`, diagrams/experiments/evaluation.py)
  evaluation.json        `hypothesis`, `episodes` (rows with `episode`, `tool`, `hook`, `cube`, `depth`,
                         `outcome`, `reason`; other fields become more columns), `successes`, `success_rate`,
                         and any further fields, shown as they are.

A multi-seed learning run (`tooluse learn --seeds A-B`): OUT/summary.json, OUT/trials_histogram.png and one
learning run per seed in OUT/seed-NN/. summary.json is
  {"scenario": "models/scenarios/default.yaml",
   "seeds": [{"seed": 0, "folder": "seed-00", "converged": true, "trials_to_convergence": 7,
              "final_hs": "tool_pose(...) :- ...", "final_hg": "tool_pose(...) :- ...", "wall_s": 181.2},
             ...],
   "distribution": {"median": 7.0, "min": 5, "max": 12, "q1": 6.0, "q3": 9.0}}
  `seeds` in seed order; `folder` is the seed's folder relative to OUT (seeds.seed_folder: seed-NN, NN the seed
  in two digits); `trials_to_convergence` is null when the seed did not converge; `distribution` holds the
  quartiles of trials to convergence over the converged seeds. Further fields, top-level or per seed, are
  shown as they are. The page shows the distribution, the histogram and a row per seed linking to its own page,
  which write_report builds too.
"""

import base64
import html
import json
from pathlib import Path

from diagrams.experiments.learning import DEMONSTRATION, attempt_name
from diagrams.experiments.seeds import seed_folder

REPORT = "report.html"
KNOWN_TRIAL_FIELDS = {"trial", "cube", "tool", "hook", "score", "selection", "pose", "outcome", "reason", "plan",
                      "cube_end", "simulated_s", "label", "example", "hs", "hg", "hs_size", "hg_size"}
EPISODE_COLUMNS = ("episode", "tool", "hook", "cube", "depth", "outcome", "reason")
KNOWN_EVALUATION_FIELDS = {"hypothesis", "episodes", "successes", "success_rate"}
KNOWN_SEED_FIELDS = {"seed", "folder", "converged", "trials_to_convergence", "final_hs", "final_hg", "wall_s"}


class ReportError(Exception):
    """A folder that holds no run to report on, or a file in it that cannot be read; the message says which."""


def write_report(directory: Path) -> list[Path]:
    """Writes DIR/report.html from the run in DIR (and, for a multi-seed run, each seed's page first); returns
    the pages written."""
    directory = Path(directory)
    if not directory.is_dir():
        raise ReportError(f"{str(directory)!r} is not a directory")
    written = []
    if (directory / "summary.json").exists():
        summary = read_json(directory / "summary.json")
        for row in summary.get("seeds", []):
            seed_dir = seed_folder(directory, row["seed"])
            if (seed_dir / "result.json").exists():
                written += write_report(seed_dir)
        text = summary_page(directory, summary)
    elif (directory / "result.json").exists():
        text = learning_page(directory, read_json(directory / "result.json"))
    elif (directory / "evaluation.json").exists():
        text = evaluation_page(directory, read_json(directory / "evaluation.json"))
    else:
        raise ReportError(f"{str(directory)!r} holds no result.json, evaluation.json or summary.json to report on")
    (directory / REPORT).write_text(text)
    return [*written, directory / REPORT]


def read_json(path: Path) -> dict:
    try:
        value = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise ReportError(f"{path} cannot be read as JSON ({error})") from None
    if not isinstance(value, dict):
        raise ReportError(f"{path} must hold a JSON object, found {type(value).__name__}")
    return value


# -- the learning run ------------------------------------------------------------------------------------------

def literals(clause: str | None) -> list[str]:
    """The body literals of a clause written as Prolog text ("head :- a(X), b(Y, c)." or "head.")."""
    if not clause or ":-" not in clause:
        return []
    body = clause.split(":-", 1)[1].strip().removesuffix(".")
    found, depth, start = [], 0, 0
    for k, char in enumerate(body):
        depth += {"(": 1, "[": 1, ")": -1, "]": -1}.get(char, 0)
        if char == "," and depth == 0:
            found.append(body[start:k].strip())
            start = k + 1
    found.append(body[start:].strip())
    return [literal for literal in found if literal and literal != "true"]


def literal_diff(before: list[str], after: list[str], fold: str = "") -> str:
    """The literals of `after`, those not in `before` marked added, then those of `before` gone, marked
    removed; with `fold`, the literals in both are folded away under the changes, behind "N fold"."""
    def items(literals_, css):
        return "".join(f'<li class="{css}">{esc(literal)}</li>' for literal in literals_)

    kept = [literal for literal in after if literal in before]
    changes = (items([literal for literal in after if literal not in before], "added")
               + items([literal for literal in before if literal not in after], "removed"))
    if fold:
        folded = (f"<details><summary>{len(kept)} {fold}</summary><ul class=\"literals\">{items(kept, 'kept')}"
                  "</ul></details>" if kept else "")
        return (f'<ul class="literals">{changes}</ul>' if changes else "") + folded
    listed = "".join(f'<li class="{"kept" if literal in before else "added"}">{esc(literal)}</li>' for literal in after)
    listed += items([literal for literal in before if literal not in after], "removed")
    return f'<ul class="literals">{listed}</ul>' if listed else '<p class="none">true</p>'


def attempts(result: dict) -> list[tuple[str, dict]]:
    """Each trial record with the name of its files in DIR (repeats of a trial are numbered)."""
    named, seen = [], {}
    for trial in result.get("trials", []):
        number = trial.get("trial", 0)
        named.append((attempt_name(number, seen.get(number, 0)), trial))
        seen[number] = seen.get(number, 0) + 1
    return named


def learning_page(directory: Path, result: dict) -> str:
    identity, summary = result.get("identity", {}), result.get("summary", {})
    demonstration = result.get("demonstration")
    if demonstration is None:
        raise ReportError(f"{directory / 'result.json'} has no demonstration: it is not a learning result")
    title = f"Learning run: {identity.get('scenario', '?')}, seed {identity.get('seed', '?')}"
    rows = [demonstration_row(directory, demonstration)]
    previous = demonstration
    for name, trial in attempts(result):
        rows.append(trial_row(directory, name, trial, previous))
        previous = trial
    replays = [name for name, _ in [(DEMONSTRATION, demonstration), *attempts(result)]
               if (directory / f"{name}.html").exists()]
    hypothesis = directory / "hypothesis.pl"
    final = hypothesis.read_text() if hypothesis.exists() else "\n\n".join(
        text for text in (summary.get("final_hs"), summary.get("final_hg")) if text)
    body = [
        f"<h1>{esc(title)}</h1>",
        summary_table(summary, identity),
        "<h2>Trials</h2>",
        '<table class="trials"><thead><tr><th>#</th><th>configuration</th><th>tool and hook, and what the robot '
        "saw when it chose</th><th>the solver's pose</th><th>outcome</th><th>h_s and h_g after the trial</th>"
        f"</tr></thead><tbody>{''.join(rows)}</tbody></table>",
        "<h2>Learning curve</h2>", image(directory / "learning_curve.png", "the learning curve"),
        "<h2>Final hypothesis</h2>", f"<pre class=\"prolog\">{esc(final)}</pre>" if final else "<p>none yet</p>",
        "<h2>Meshcat replays</h2>",
        "<ul>" + "".join(f'<li><a href="{name}.html">{name}</a></li>' for name in replays) + "</ul>" if replays
        else "<p>none recorded (run <code>tooluse learn --record</code>)</p>",
    ]
    return page(title, body)


def summary_table(summary: dict, identity: dict) -> str:
    cells = {"scenario": identity.get("scenario"), "seed": identity.get("seed"),
             "settings": identity.get("settings"), **summary}
    return key_values({k: v for k, v in cells.items() if k not in ("final_hs", "final_hg")})


def demonstration_row(directory: Path, demonstration: dict) -> str:
    cube = demonstration.get("cube", {})
    new_action = demonstration.get("new_action")
    action = ""
    if new_action:
        action = ("<details><summary>the new action it shows</summary>"
                  + "".join(f"<p><b>{part}</b></p>{literal_diff(new_action.get(part, []), new_action.get(part, []))}"
                            for part in ("pre", "add", "delete")) + "</details>")
    return row(DEMONSTRATION, "0<br><span class=\"label\">demonstration</span>", configuration(cube),
               choice_cell(directory, DEMONSTRATION, demonstration.get("tool"), None, "the teacher's tool"),
               "<p>the teacher's</p>", outcome_cell(demonstration.get("outcome"), "demonstration", "", [])
               + action,
               hypothesis_cell({}, demonstration), "")


def trial_row(directory: Path, name: str, trial: dict, previous: dict) -> str:
    number = esc(trial.get("trial", "?"))
    first = attempt_name(trial.get("trial", 0))
    if name != first:  # a repeat after an execution error
        number += f'<br><span class="label">{esc(name.removeprefix(first + "_").replace("_", " "))}</span>'
    how = ", ".join(f"{k} {trial[k]}" for k in ("selection", "score") if trial.get(k) is not None)
    extra = {k: v for k, v in trial.items() if k not in KNOWN_TRIAL_FIELDS}
    return row(name, number, configuration(trial.get("cube", {})),
               choice_cell(directory, name, trial.get("tool"), trial.get("hook"), how),
               pose_cell(trial.get("pose")),
               outcome_cell(trial.get("outcome"), trial.get("label"), trial.get("reason", ""), trial.get("plan", [])),
               hypothesis_cell(previous, trial), key_values(extra) if extra else "")


def row(name: str, number, *cells) -> str:
    """A trial's row, its id the attempt's name (report.html#trial_03 links to it)."""
    *shown, extra = cells
    more = f'<tr class="more"><td></td><td colspan="5">{extra}</td></tr>' if extra else ""
    return (f'<tr id="{name}"><td class="number">{number}</td>{"".join(f"<td>{cell}</td>" for cell in shown)}</tr>'
            + more)


def configuration(cube: dict) -> str:
    depth = cube.get("depth")
    return (f"cube against the <b>{esc(cube.get('side', '?'))}</b> wall"
            + (f", {depth:.3f} m deep" if isinstance(depth, int | float) else ""))


def choice_cell(directory: Path, name: str, tool, hook, how: str) -> str:
    picture = directory / f"{name}_selection.png"
    chosen = (f"<p>tool <b>{esc(tool or '-')}</b>" + (f", hook <b>{esc(hook)}</b>" if hook else "") + "</p>"
              + (f"<p class=\"how\">{esc(how)}</p>" if how else ""))
    replay = (f'<p><a href="{name}.html">Meshcat replay</a></p>' if (directory / f"{name}.html").exists() else "")
    if not picture.exists():
        return chosen + "<p class=\"none\">no image of the first look</p>" + replay
    return (chosen + f'<a href="{picture.name}">{image(picture, f"{name}: the first look, marked", "look")}</a>'
            + replay)


def pose_cell(pose) -> str:
    if not pose:
        return '<p class="none">no pose was planned</p>'
    if not pose.get("solved"):
        return f"<p>no pose: {esc(pose.get('reason', ''))}</p>"
    text = f"<p>move the held tool by x {metres(pose.get('dx'))}, y {metres(pose.get('dy'))}</p>"
    if pose.get("dropped"):
        text += "<p>dropped to solve it:</p>" + literal_diff(pose["dropped"], pose["dropped"])
    return text


def metres(value) -> str:
    return f"{value:+.3f} m" if isinstance(value, int | float) else "?"


def outcome_cell(outcome, label, reason: str, plan: list) -> str:
    text = f'<p class="outcome {esc(outcome or "")}">{esc(outcome or "?")}</p>'
    text += f'<p class="label">{esc(label or "")}</p>'
    text += f"<p>{esc(reason)}</p>" if reason else ""
    text += f"<p class=\"plan\">{esc(' → '.join(plan))}</p>" if plan else ""
    return text


def hypothesis_cell(previous: dict, current: dict) -> str:
    """h_s and h_g of `current` against `previous` (none: the first hypothesis). h_s's unchanged literals are
    folded away; h_g is short and listed whole."""
    parts = []
    for key, name, fold in (("hs", "h<sub>s</sub>", "unchanged" if previous else "literals"),
                            ("hg", "h<sub>g</sub>", "")):
        before, after = literals(previous.get(key)), literals(current.get(key))
        sizes = f"{len(before)} → {len(after)}" if previous else f"{len(after)}"
        parts.append(f'<div class="{key}"><p>{name}: {sizes} literals</p>'
                     f"{literal_diff(before if previous else after, after, fold)}</div>")
    return "".join(parts)


# -- the evaluation --------------------------------------------------------------------------------------------

def evaluation_page(directory: Path, evaluation: dict) -> str:
    episodes = evaluation.get("episodes", [])
    title = f"Evaluation of {evaluation.get('hypothesis', '?')}"
    columns = list(EPISODE_COLUMNS) + [k for k in dict.fromkeys(k for e in episodes for k in e)
                                       if k not in EPISODE_COLUMNS]
    head = "".join(f"<th>{esc(c)}</th>" for c in columns)
    rows = "".join("<tr>" + "".join(f'<td class="{esc(c)} {esc(str(e.get("outcome", "")))}">'
                                    f'{metres(e[c]).lstrip("+") if c == "depth" and c in e else cell(e.get(c))}</td>'
                                    for c in columns) + "</tr>" for e in episodes)
    successes, rate = evaluation.get("successes"), evaluation.get("success_rate")
    extra = {k: v for k, v in evaluation.items() if k not in KNOWN_EVALUATION_FIELDS}
    body = [f"<h1>{esc(title)}</h1>",
            f"<p class=\"rate\">success rate <b>{successes}/{len(episodes)}</b>"
            + (f" ({100 * rate:.0f} %)" if isinstance(rate, int | float) else "") + "</p>",
            key_values(extra) if extra else "",
            f'<table class="episodes"><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>']
    return page(title, body)


# -- the multi-seed run ----------------------------------------------------------------------------------------

def summary_page(directory: Path, summary: dict) -> str:
    seeds = summary.get("seeds", [])
    title = f"Learning over {len(seeds)} seeds: {summary.get('scenario', '?')}"
    extra_columns = [k for k in dict.fromkeys(k for s in seeds for k in s) if k not in KNOWN_SEED_FIELDS]
    head = ("<th>seed</th><th>converged</th><th>trials to convergence</th><th>final h<sub>g</sub></th>"
            "<th>wall time</th>" + "".join(f"<th>{esc(c)}</th>" for c in extra_columns) + "<th>report</th>")
    rows = []
    for s in seeds:
        folder = seed_folder(directory, s["seed"])
        name = esc(folder.name)
        link = f'<a href="{name}/{REPORT}">{name}</a>' if (folder / REPORT).exists() else name
        wall = s.get("wall_s")
        rows.append(f"<tr><td>{cell(s.get('seed'))}</td><td>{cell(s.get('converged'))}</td>"
                    f"<td>{cell(s.get('trials_to_convergence'))}</td>"
                    f"<td><pre class=\"prolog\">{esc(s.get('final_hg') or '')}</pre></td>"
                    f"<td>{f'{wall:.0f} s' if isinstance(wall, int | float) else '?'}</td>"
                    + "".join(f"<td>{cell(s.get(c))}</td>" for c in extra_columns) + f"<td>{link}</td></tr>")
    rest = {k: v for k, v in summary.items() if k not in ("scenario", "seeds", "distribution")}
    body = [f"<h1>{esc(title)}</h1>",
            "<h2>Trials to convergence</h2>", key_values(summary.get("distribution", {})),
            image(directory / "trials_histogram.png", "the histogram of trials to convergence"),
            key_values(rest) if rest else "",
            "<h2>Seeds</h2>",
            f'<table class="seeds"><thead><tr>{head}</tr></thead><tbody>{"".join(rows)}</tbody></table>']
    return page(title, body)


# -- pieces ----------------------------------------------------------------------------------------------------

def esc(text) -> str:
    return html.escape(str(text))


def cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, str | int | bool):
        return esc(value)
    return f"<code>{esc(json.dumps(value, sort_keys=True))}</code>"


def key_values(values: dict) -> str:
    rows = "".join(f"<tr><th>{esc(k)}</th><td>{cell(v)}</td></tr>" for k, v in values.items())
    return f'<table class="facts">{rows}</table>'


def image(path: Path, alt: str, css: str = "figure") -> str:
    """The PNG embedded as a data URI, or a note that it is missing."""
    if not path.exists():
        return f'<p class="none">{esc(alt)}: {esc(path.name)} is missing</p>'
    data = base64.b64encode(path.read_bytes()).decode()
    return f'<img class="{css}" alt="{esc(alt)}" src="data:image/png;base64,{data}">'


STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.35em 0.5em; vertical-align: top; text-align: left; }
table.trials td:last-child { min-width: 22em; }
thead th { background: #eee; position: sticky; top: 0; }
table.facts th { background: #f6f6f6; font-weight: 600; }
td.number { font-weight: 600; text-align: center; }
tr[id] { scroll-margin-top: 3.5em; }
img.look { width: 460px; display: block; border: 1px solid #999; }
img.figure { max-width: 100%; }
ul.literals { list-style: none; margin: 0.2em 0; padding: 0; font: 12px/1.35 ui-monospace, monospace; }
li.kept { color: #555; }
li.added { background: #d7f5d3; color: #0b5d00; font-weight: 600; }
li.added::before { content: "+ "; }
li.removed { background: #fbdcdc; color: #8d0000; text-decoration: line-through; }
li.removed::before { content: "− "; }
.outcome { font-weight: 700; text-transform: uppercase; margin: 0; }
.outcome.success { color: #0b7d00; } .outcome.failure { color: #b00000; } .outcome.error { color: #8a6d00; }
.label, .how, .none, .plan { color: #666; font-size: 12px; }
pre.prolog { background: #f6f6f6; padding: 0.6em; font-size: 12px; white-space: pre-wrap; }
tr.more td { background: #fafafa; font-size: 12px; }
td.success { background: #eef9ec; } td.failure { background: #fbeeee; } td.error { background: #fbf6e4; }
p { margin: 0.2em 0; }
"""


def page(title: str, body: list[str]) -> str:
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>'
            f"<style>{STYLE}</style></head>\n<body>\n" + "\n".join(part for part in body if part)
            + "\n</body></html>\n")
