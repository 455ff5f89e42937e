"""What every report page is made of: numbers rounded to what they mean, Prolog clauses read into literals, images
embedded, and fields the pages do not know shown by their names' conventions, so that a result with more fields
still renders whole and readable (never None, NaN or raw JSON)."""

import base64
import json
import math
from pathlib import Path

from systems.messages import grasp_of

MISSING = "–"


class ReportError(Exception):
    """A folder that holds no run to report on, or a file in it that cannot be read; the message says which."""


def read_json(path: Path) -> dict:
    try:
        value = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise ReportError(f"{path} cannot be read as JSON ({error})") from None
    if not isinstance(value, dict):
        raise ReportError(f"{path} must hold a JSON object, found {type(value).__name__}")
    return value


# -- numbers ---------------------------------------------------------------------------------------------------

def is_number(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def mm(metres, signed: bool = False) -> str:
    """Metres as millimetres, to 0.1 mm."""
    if not is_number(metres):
        return MISSING
    return f"{1000 * metres:{'+' if signed else ''}.1f} mm".replace("-", "−")


def degrees(value, signed: bool = True) -> str:
    if not is_number(value):
        return MISSING
    value = 0.0 if round(value, 1) == 0 else value  # no -0.0
    return f"{value:{'+' if signed else ''}.1f}°".replace("-", "−")


def seconds(value) -> str:
    if not is_number(value):
        return MISSING
    return f"{value:.0f} s" if abs(value) >= 100 else f"{value:.1f} s"


def percent(rate) -> str:
    if not is_number(rate):
        return MISSING
    return f"{100 * rate:.0f} %"


def interval(bounds) -> str:
    """A rate's interval, [low, high] as fractions, in per cent."""
    if not is_interval(bounds):
        return MISSING
    return f"{100 * bounds[0]:.0f}–{100 * bounds[1]:.0f} %"


def is_interval(value) -> bool:
    return isinstance(value, list | tuple) and len(value) == 2 and all(is_number(v) and 0 <= v <= 1 for v in value)


def plain_number(value) -> str:
    if isinstance(value, int):
        return str(value)
    return f"{value:.4g}".replace("-", "−")


def words(key: str) -> str:
    """A field's or an atom's name as words: trials_to_convergence -> trials to convergence."""
    return str(key).replace("_", " ")


# -- fields the pages know only by the conventions of their names -----------------------------------------------

# A field's unit by the end of its name, as the result files name them.
UNITS = (("_deg", degrees), ("_s", seconds), ("time_limit", seconds), ("_m", mm), ("depth", mm))


def field_value(key: str, value):
    """A value for the page: text for a scalar, a list of such for a list of scalars, or a structure the templates
    render (see `fields`); None when there is nothing to show."""
    if value is None or value == "" or value == [] or value == {} or (isinstance(value, float) and not
                                                                       math.isfinite(value)):
        return None
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, str):
        return value
    if is_number(value):
        if "rate" in key and 0 <= value <= 1:
            return percent(value)
        for suffix, shown in UNITS:
            if str(key).endswith(suffix):
                return shown(value)
        return plain_number(value)
    if "wilson" in key and is_interval(value):
        return interval(value)
    if isinstance(value, dict):
        return {"fields": fields(value)}
    if isinstance(value, list | tuple):
        if all(isinstance(v, dict) for v in value):
            return {"table": table(value)}
        shown = [field_value(key, v) for v in value]
        if all(isinstance(v, str) for v in shown if v is not None):
            return ", ".join(v for v in shown if v is not None) or None
        return {"items": [v for v in shown if v is not None]}
    return str(value)


def fields(values: dict, leave_out=()) -> list[tuple[str, object]]:
    """(label, value) of each field with something to show, by field_value."""
    shown = []
    for key, value in values.items():
        if key in leave_out:
            continue
        text = field_value(key, value)
        if text is not None:
            shown.append((label(key), text))
    return shown


def label(key: str) -> str:
    """A field's name as words, less the unit its value is shown in: time_limit_s -> time limit."""
    for suffix in (ending for ending, _ in UNITS if ending.startswith("_")):
        if str(key).endswith(suffix) and len(str(key)) > len(suffix):
            return words(str(key).removesuffix(suffix))
    return words(key)


def table(rows: list[dict]) -> dict:
    """A list of objects as a table: a column per field any row has, cells by field_value."""
    columns = list(dict.fromkeys(k for row in rows for k in row))
    return {"columns": [words(c) for c in columns],
            "rows": [[field_value(c, row.get(c)) for c in columns] for row in rows]}


# -- Prolog ----------------------------------------------------------------------------------------------------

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


def clauses(value) -> list[str]:
    """A hypothesis as its clauses' texts: one clause, or a set of them."""
    if isinstance(value, str):
        return [value] if value.strip() else []
    if isinstance(value, list | tuple):
        return [text for text in value if isinstance(text, str) and text.strip()]
    return []


def clause_literals(value) -> list[str]:
    """The body literals of every clause of a hypothesis, in order, each once."""
    return list(dict.fromkeys(literal for text in clauses(value) for literal in literals(text)))


def changes(before: list[str], after: list[str]) -> tuple[list[str], list[str]]:
    """The literals that entered (in `after` only) and left (in `before` only)."""
    return [lit for lit in after if lit not in before], [lit for lit in before if lit not in after]


def hypothesis_clauses(record: dict, key: str = "hg", each: str = "g") -> list[str]:
    """The clauses of a record's G: its list of them (`g`, or a summary's `final_g`) when it has one, else its one
    clause's text (`hg`)."""
    listed = clauses(record.get(each))
    return listed or clauses(record.get(key))


# -- grasps ----------------------------------------------------------------------------------------------------

# The end of the tool's handle the hand takes in each grasp (docs/conventions.md): grasp 1 near the front end, the
# hooks' end away from the hand; grasp 2 near the back end, the hooks' end.
GRASP_ENDS = {1: "front", 2: "back"}


def grasp_number(grasp) -> int | None:
    """A grasp as its number: from a handle object's name (<tool>_grasp_<k>) or the number itself; None for
    anything else."""
    if isinstance(grasp, str):
        try:
            return grasp_of(grasp)[1]
        except ValueError:
            return None
    return grasp if grasp in GRASP_ENDS else None


def grasp_text(grasp) -> str | None:
    """Which end of the tool the hand holds: 'its back end (grasp 2)'; None when there is no grasp."""
    number = grasp_number(grasp)
    return None if number is None else f"its {GRASP_ENDS[number]} end (grasp {number})"


# -- images ----------------------------------------------------------------------------------------------------

def data_uri(path: Path) -> str | None:
    """A PNG embedded as a data URI; None when the file is not there."""
    path = Path(path)
    if not path.is_file():
        return None
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode()
