"""The multi-seed page: a `tooluse learn --seeds A-B` folder (diagrams/experiments/seeds.py): summary.json,
trials_histogram.png and a learning run per seed in its folder (seeds.seed_folder: seed-NN).

The page shows the trials to convergence over the seeds and their histogram, the final h_g of each seed (the
seeds that learned the same clauses grouped), and a row per seed linking to its own page.
"""

from pathlib import Path

from diagrams.apps.report.learning import untested_literals
from diagrams.apps.report.pieces import (
    data_uri,
    field_value,
    fields,
    hypothesis_clauses,
    plain_number,
    seconds,
    words,
)
from diagrams.experiments.seeds import seed_folder

# The seed fields the rows show in their own columns; others get columns of their own.
SEED_COLUMNS = {"seed", "folder", "converged", "converged_except", "trials", "trials_to_convergence", "final_hs",
                "final_hg", "final_g", "final_hs_size", "final_hg_size", "untested", "not_carried_out", "stopped",
                "wall_s"}


def seed_dirs(directory: Path, summary: dict) -> list[Path]:
    return [seed_folder(directory, row["seed"]) for row in summary.get("seeds", [])]


def context(directory: Path, summary: dict) -> dict:
    runs = summary.get("seeds", [])
    extra_columns = list(dict.fromkeys(k for s in runs for k in s if k not in SEED_COLUMNS))
    distribution = summary.get("trials_to_convergence") or {}
    return {
        "title": " · ".join(str(part) for part in (f"Learning over {len(runs)} seeds", summary.get("task"),
                                                   summary.get("scenario")) if part),
        "headline": distribution_line(distribution, runs),
        "histogram": data_uri(directory / "trials_histogram.png"),
        "groups": hg_groups(directory, runs),
        "columns": [words(c) for c in extra_columns],
        "seeds": [seed_row(directory, s, extra_columns) for s in runs],
        "settings": fields(summary.get("settings", {})),
        "facts": fields({k: v for k, v in summary.items()
                         if k not in ("seeds", "trials_to_convergence", "settings", "scenario",
                                      "task")}),
    }


def distribution_line(distribution: dict, runs: list[dict]) -> str:
    converged = distribution.get("converged", sum(bool(r.get("converged")) for r in runs))
    line = f"Converged in {converged} of {distribution.get('seeds', len(runs))} seeds"
    excepted = sum(bool(r.get("converged_except")) for r in runs)
    if excepted:
        line += (f" ({excepted} more converged except for experiments not carried out, which counts as not "
                 f"converged)")
    if converged and distribution.get("min") is not None and distribution.get("min") == distribution.get("max"):
        line += f"; trials to convergence: {plain_number(distribution['min'])} in every one"
    elif converged and distribution.get("median") is not None:
        line += f"; trials to convergence: median {plain_number(distribution['median'])}"
        if distribution.get("q1") is not None and distribution.get("q3") is not None:
            line += f" (quartiles {plain_number(distribution['q1'])}–{plain_number(distribution['q3'])})"
        if distribution.get("min") is not None and distribution.get("max") is not None:
            line += f", from {plain_number(distribution['min'])} to {plain_number(distribution['max'])}"
    return line + "."


def link(directory: Path, row: dict) -> str | None:
    folder = seed_folder(directory, row["seed"])
    return f"{folder.name}/report.html" if (folder / "report.html").exists() else None


def hg_groups(directory: Path, runs: list[dict]) -> list[dict]:
    """The distinct final h_g's, the most often learned first, each with the seeds that learned it; the seeds
    that learned nothing last."""
    groups: dict[tuple, list[dict]] = {}
    for row in runs:
        key = tuple(" ".join(text.split()) for text in hypothesis_clauses(row, "final_hg", "final_g"))
        groups.setdefault(key, []).append(row)
    shown = [{"clauses": hypothesis_clauses(rows[0], "final_hg", "final_g"),
              "seeds": [{"seed": r.get("seed"), "href": link(directory, r)} for r in rows],
              "why": "; ".join(dict.fromkeys(r["stopped"] for r in rows if r.get("stopped"))) if not key else ""}
             for key, rows in groups.items()]
    return sorted(shown, key=lambda g: (not g["clauses"], -len(g["seeds"])))


def seed_row(directory: Path, row: dict, extra_columns: list[str]) -> dict:
    return {"seed": row.get("seed"), "href": link(directory, row), "folder": seed_folder(directory, row["seed"]).name,
            "state": seed_state(row),
            "untested": untested_literals(row.get("untested")),
            "not_carried_out": [text for text in row.get("not_carried_out") or [] if isinstance(text, str)],
            "trials": row.get("trials"), "to_convergence": row.get("trials_to_convergence"),
            "sizes": (f"{row['final_hs_size']}, {row['final_hg_size']}"
                      if row.get("final_hs_size") is not None and row.get("final_hg_size") is not None else None),
            "stopped": row.get("stopped") or "", "wall": seconds(row["wall_s"]) if row.get("wall_s") else None,
            "more": [field_value(c, row.get(c)) for c in extra_columns]}


def seed_state(row: dict) -> str:
    if row.get("converged"):
        return "converged"
    if row.get("converged_except"):
        count = len(row["converged_except"])
        return (f"converged except for {count} experiment{'s' if count != 1 else ''} not carried out: not "
                f"converged")
    return "did not converge" if row.get("final_hs") else "could not learn"
