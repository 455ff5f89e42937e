"""The plots of the experiments: a learning run's curve (each trial's outcome, and the sizes of h_s and h_g after
it), a multi-seed run's histogram of trials to convergence, and an evaluation's outcomes over the cube's depth and
the tube's yaw."""

import io
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

MARKERS = {"success": ("o", "tab:green"), "failure": ("x", "tab:red"), "error": ("s", "tab:grey")}


def plot_learning_curve(result: dict, path: Path) -> None:
    demonstration = result["demonstration"]
    trials = [demonstration | {"trial": 0, "outcome": demonstration["outcome"]}] + result["trials"]
    figure, (outcomes, sizes) = plt.subplots(2, 1, sharex=True, figsize=(8, 5), height_ratios=[1, 2])
    for outcome, (marker, color) in MARKERS.items():
        xs = [k for k, t in enumerate(trials) if t["outcome"] == outcome]
        outcomes.scatter(xs, [1 if outcome == "success" else 0] * len(xs), marker=marker, color=color,
                         label=outcome, zorder=3)
    outcomes.set_yticks([0, 1], ["failed", "succeeded"])
    outcomes.set_ylim(-0.5, 1.5)
    outcomes.legend(loc="center right", fontsize=8)
    outcomes.set_title("Tool use learning: trial 0 is the teacher's demonstration")
    xs = list(range(len(trials)))
    sizes.plot(xs, [t["hs_size"] for t in trials], "-o", label="|h_s| (literals)")
    sizes.plot(xs, [t["hg_size"] for t in trials], "-s", label="|h_g| (literals)")
    sizes.set_xlabel("trial (attempts, repeats included)")
    sizes.xaxis.get_major_locator().set_params(integer=True)
    sizes.set_ylabel("literals")
    sizes.legend(fontsize=8)
    sizes.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def plot_trials_histogram(summary: dict, path: Path) -> None:
    """How many seeds converged after each number of trials, and how many did not converge."""
    runs = summary["seeds"]
    converged = [r["trials_to_convergence"] for r in runs if r["converged"]]
    figure, axes = plt.subplots(figsize=(7, 4))
    top = max(converged + [summary["settings"]["max_trials"]])
    axes.hist(converged, bins=[k - 0.5 for k in range(top + 2)], color="tab:blue", edgecolor="white",
              label="converged")
    not_converged = len(runs) - len(converged)
    if not_converged:
        axes.bar([top + 2], [not_converged], width=0.9, color="tab:grey", label="did not converge")
    distribution = summary["trials_to_convergence"]
    median = "" if distribution["median"] is None else f", median {distribution['median']:g}"
    axes.set_title(f"Trials to convergence over {len(runs)} seeds ({len(converged)} converged{median})")
    axes.set_xlabel("trials to convergence (repeats not counted)")
    axes.set_ylabel("seeds")
    axes.yaxis.get_major_locator().set_params(integer=True)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


# Each outcome's marker and colour in the evaluation plot; an outcome not listed gets OTHER.
OUTCOME_MARKERS = {**MARKERS, "unreachable": ("v", "tab:purple"), "no_tool": ("D", "tab:orange")}
OTHER = ("^", "tab:brown")


def evaluation_svg(episodes: list[dict]) -> str:
    """The outcomes of an evaluation's episodes over the cube's depth and the tube's yaw, as SVG text: a marker
    per episode with both (in the group `outcome_<outcome>`, linking to the page's row `episode_<N>`), coloured
    by its outcome."""
    place = "zone" if any("zone_yaw_deg" in e for e in episodes) else "tube"  # the reach task's zone, or the tube
    key = f"{place}_yaw_deg"
    placed = [e for e in episodes if _number(e.get("cube", {}).get("depth")) and _number(e.get(key))]
    figure, axes = plt.subplots(figsize=(7.5, 3.8))
    for outcome in dict.fromkeys(e["outcome"] for e in placed):
        shown = [e for e in placed if e["outcome"] == outcome]
        marker, color = OUTCOME_MARKERS.get(outcome, OTHER)
        points = axes.scatter([1000 * e["cube"]["depth"] for e in shown], [e[key] for e in shown],
                              marker=marker, color=color, s=46, label=f"{outcome.replace('_', ' ')} ({len(shown)})",
                              zorder=3)
        points.set_gid(f"outcome_{outcome}")
        points.set_urls([f"#episode_{e['episode']}" for e in shown])
    axes.set_xlabel("cube depth behind the mouth (mm)" if place == "tube" else "cube depth beyond the zone (mm)")
    axes.set_ylabel(f"{place} yaw (degrees)")
    axes.grid(alpha=0.3)
    if placed:
        axes.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    figure.tight_layout()
    text = io.StringIO()
    with plt.rc_context({"svg.hashsalt": "tooluse", "svg.fonttype": "none"}):
        figure.savefig(text, format="svg", metadata={"Date": None})
    plt.close(figure)
    svg = text.getvalue()
    return svg[svg.index("<svg"):].replace(' target="_blank"', "")  # the links go to rows of the same page


def _number(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
