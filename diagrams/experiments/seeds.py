"""Learning over many seeds: one whole learning run per seed, each in OUT/seed-NN/ exactly as `tooluse learn
--seed NN --out OUT/seed-NN` writes it, then OUT/summary.json and OUT/trials_histogram.png over the seeds.

Each seed's run is one call of `learn_seed`, in this process or as a Ray task (diagrams/experiments/parallel.py).
It learns in a temporary folder of its worker's and hands back the files it wrote, so that workers on other
machines need no shared file system. After every trial it reports the trial's line and its result.json so far
to the run's `SeedJournal`, and this process writes that result.json into OUT/seed-NN/ at once. So a multi-seed
learn stopped and started again with the same OUT resumes every seed after its last finished trial, as a single
run does; and a seed whose worker died is run again by Ray from its last finished trial.

summary.json holds, per seed: its folder, whether it converged (h_s and G agree on every candidate at hand) or
converged only except for candidates that could not be carried out (`converged_except` lists them; such a seed
counts as not converged), its trials (repeats not counted) and trials to convergence (null if it did not converge),
the final h_s and h_g as text with their sizes (`final_g`: each clause of G), the conditions of h_s it never tested
and why (`untested`) and the experiments it could not carry out (`not_carried_out`), why it stopped early (if it
did; for a seed that could not learn at all, such as one whose demonstration failed, why) and the wall time this
invocation spent on it; over the seeds that converged, the distribution of
trials to convergence (median, min, max, quartiles: numpy's linear percentiles). The wall times make
summary.json differ from run to run; each seed's result.json is the same, bit for bit, for any number of
workers.
"""

import dataclasses as dc
import json
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from diagrams.experiments.learning import LearningRun, LearningSettings, files_left
from diagrams.experiments.learning_result import same_run
from diagrams.experiments.parallel import Workers, ask, scenario_from_text, scenario_text, tell
from diagrams.experiments.results import file_digest, write_atomically
from diagrams.experiments.version_space import LearningError
from diagrams.scenario_loading import LoadScenario


def seed_folder(out: Path, seed: int) -> Path:
    return Path(out) / f"seed-{seed:02d}"


class SeedJournal:
    """What the seeds' runs report while they learn: each seed's latest result.json, which a run started again
    resumes from, and the trials' lines. `on_report(seed, line, result_text)` is called with each report when
    the journal lives in the process that reads it; as a Ray actor it keeps them until `take`. A report's
    result_text is None before the run's first result.json."""

    def __init__(self, latest: dict[int, str], on_report: Callable[[int, str, str | None], None] | None = None):
        self._latest, self._on_report, self._reports = dict(latest), on_report, []

    def latest(self, seed: int) -> str | None:
        return self._latest.get(seed)

    def report(self, seed: int, line: str, result_text: str | None) -> None:
        if result_text is not None:
            self._latest[seed] = result_text
        if self._on_report is not None:
            self._on_report(seed, line, result_text)
        else:
            self._reports.append((seed, line, result_text))

    def take(self) -> list[tuple[int, str, str | None]]:
        reports, self._reports = self._reports, []
        return reports


def learn_seed(scenario_yaml: str, scenario_name: str, scenario_bytes: bytes, seed: int,
               settings: LearningSettings, record: bool, journal) -> dict:
    """One seed's whole learning run, in a temporary folder started from the journal's latest result.json for
    the seed: the files it wrote ({name: bytes}), its result's summary and its wall time."""
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix=f"tooluse-seed-{seed:02d}-") as work:
        scenario_path = Path(work) / scenario_name  # the scenario file's name and content identify the run
        scenario_path.write_bytes(scenario_bytes)
        out = Path(work) / "run"
        out.mkdir()
        latest = ask(journal, "latest", seed)
        if latest is not None:
            (out / "result.json").write_text(latest)

        def progress(line: str) -> None:
            # The demonstration's line comes before its result.json is first written.
            saved = out / "result.json"
            tell(journal, "report", seed, line, saved.read_text() if saved.exists() else None)

        try:
            result = LearningRun(scenario_from_text(scenario_yaml), scenario_path, seed, out, settings,
                                 record=record, progress=progress).run()
            summary, error = result.summary.to_json(), None
        except LearningError as failed:  # this seed cannot learn (its demonstration failed): the others go on
            summary, error = None, str(failed)
            tell(journal, "report", seed, f"cannot learn: {error}", None)
        ask(journal, "latest", seed)  # every report of this run has reached the journal before the run ends
        files = {p.name: p.read_bytes() for p in sorted(out.iterdir()) if p.is_file()}
    return {"files": files, "summary": summary, "error": error, "wall_s": time.perf_counter() - start}


def learn_seeds(scenario_file: Path, seeds: list[int], out: Path, settings: LearningSettings, workers: Workers,
                progress: Callable[[str], None] = print, seed_done: Callable[[int], None] = lambda seed: None,
                record: bool = False) -> dict:
    """Learns every seed (see the module's doc) on `workers`; writes each seed's folder, summary.json and
    trials_histogram.png into `out`, and returns the summary."""
    scenario_file, out = Path(scenario_file), Path(out)
    scenario = LoadScenario(scenario_file)
    if out.exists() and not out.is_dir():
        raise LearningError(f"--out: {str(out)!r} is not a directory")
    latest = {seed: text for seed in seeds
              if (text := _previous_result(scenario, scenario_file, seed, out, settings)) is not None}
    finished: set[int] = set()

    def write_report(seed: int, line: str, result_text: str | None) -> None:
        if result_text is not None and seed not in finished:  # a late report must not replace the final files
            folder = seed_folder(out, seed)
            folder.mkdir(parents=True, exist_ok=True)
            write_atomically(folder / "result.json", result_text)
        progress(f"seed {seed:2d}: {line}")

    def write_seed(index: int, returned: dict) -> None:
        seed = seeds[index]
        finished.add(seed)
        folder = seed_folder(out, seed)
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in returned["files"].items():
            temporary = folder / (name + ".partial")
            temporary.write_bytes(data)
            temporary.replace(folder / name)
        seed_done(seed)

    journal = workers.shared(SeedJournal, latest, None if workers.uses_ray else write_report)
    text, data = scenario_text(scenario), scenario_file.read_bytes()
    returned = workers.map(learn_seed, [(text, scenario_file.name, data, seed, settings, record, journal)
                                        for seed in seeds],
                           done=write_seed, poll=lambda: [write_report(*r) for r in ask(journal, "take")])
    summary = seeds_summary(scenario_file, settings, seeds, returned)
    write_atomically(out / "summary.json", json.dumps(summary, indent=1) + "\n")
    from diagrams.experiments.plots import plot_trials_histogram

    plot_trials_histogram(summary, out / "trials_histogram.png")
    return summary


def _previous_result(scenario, scenario_file: Path, seed: int, out: Path, settings: LearningSettings) -> str | None:
    """The seed's result.json from an earlier invocation, if it is this run's; refuses a folder that holds other
    files or another run's results before any seed starts."""
    folder = seed_folder(out, seed)
    if not folder.exists():
        return None
    path = folder / "result.json"
    if folder.is_dir() and not path.exists() and not files_left(folder):
        return None  # a seed whose demonstration failed: it starts again
    if not folder.is_dir() or not path.is_file():
        raise LearningError(f"--out: {str(folder)!r} is not a seed's folder of a learning run; give another --out")
    text = path.read_text()
    try:
        identity = json.loads(text).get("identity", {})
    except json.JSONDecodeError as error:
        raise LearningError(f"{path} is not a learning result ({error})") from None
    if not same_run(identity, LearningRun(scenario, scenario_file, seed, folder, settings).identity):
        raise LearningError(f"--out: {str(folder)!r} holds another run's results (scenario "
                            f"{identity.get('scenario')!r}, seed {identity.get('seed')!r}); use another folder")
    return text


def seeds_summary(scenario_file: Path, settings: LearningSettings, seeds: list[int], returned: list[dict]) -> dict:
    runs = []
    for seed, run in zip(seeds, returned, strict=True):
        # A seed that could not learn at all has no summary of its own: nothing learned, and why.
        s = run["summary"] or {"converged": False, "converged_except": None, "untested": None,
                               "not_carried_out": None, "trials": 0, "trials_to_convergence": None, "final_hs": None,
                               "final_hg": None, "final_g": None, "final_hs_size": None, "final_hg_size": None,
                               "stopped": run["error"]}
        runs.append({"seed": seed, "folder": seed_folder(Path(), seed).name, "converged": s["converged"],
                     "converged_except": s["converged_except"], "trials": s["trials"],
                     "trials_to_convergence": s["trials_to_convergence"], "final_hs": s["final_hs"],
                     "final_hg": s["final_hg"], "final_g": s["final_g"], "final_hs_size": s["final_hs_size"],
                     "final_hg_size": s["final_hg_size"], "untested": s["untested"],
                     "not_carried_out": s["not_carried_out"], "stopped": s["stopped"],
                     "wall_s": round(run["wall_s"], 3)})
    return {"scenario": scenario_file.name, "scenario_sha256": file_digest(scenario_file),
            "settings": dc.asdict(settings), "seeds": runs,
            "trials_to_convergence": distribution([r["trials_to_convergence"] for r in runs if r["converged"]],
                                                  len(runs))}


def distribution(values: list[int], of: int) -> dict:
    """Median, min, max and quartiles of `values` (None when empty), and how many of `of` seeds they are."""
    if not values:
        return {"converged": 0, "seeds": of, "median": None, "min": None, "max": None, "q1": None, "q3": None}
    q1, median, q3 = (float(q) for q in np.percentile(values, [25, 50, 75]))
    return {"converged": len(values), "seeds": of, "median": median, "min": int(min(values)),
            "max": int(max(values)), "q1": q1, "q3": q3}
