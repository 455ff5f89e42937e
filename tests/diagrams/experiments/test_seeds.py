"""A multi-seed learn in this process (no Ray), its learning runs replaced by stand-ins: a seed that cannot learn
(its demonstration failed) is reported with why, and the other seeds still learn and are summarised."""

import json

import diagrams.experiments.seeds as seeds_module
from diagrams.experiments.learning import LearningError, LearningSettings
from diagrams.experiments.parallel import Workers
from diagrams.scenario import MODELS_DIR

SHORT = MODELS_DIR / "scenarios" / "short.yaml"
FAILED_DEMONSTRATION = "the demonstration never took the cube out of the tube as the robot saw it"


class StandInRun:
    """A LearningRun that converges after seed + 3 trials, except for seed 1, whose demonstration fails."""

    def __init__(self, scenario, scenario_file, seed, out, settings, record=False, progress=print):
        self.seed, self.out, self.progress = seed, out, progress

    def run(self) -> dict:
        if self.seed == 1:
            raise LearningError(FAILED_DEMONSTRATION)
        trials = self.seed + 3
        summary = {"converged": True, "trials": trials, "trials_to_convergence": trials, "final_hs": "h_s.",
                   "final_hg": "h_g.", "final_hs_size": 15, "final_hg_size": 3, "stopped": ""}
        (self.out / "result.json").write_text(json.dumps({"summary": summary}))
        self.progress(f"converged after {trials} trials")
        return {"summary": summary}


def test_a_seed_that_cannot_learn_is_reported_and_the_others_go_on(tmp_path, monkeypatch):
    monkeypatch.setattr(seeds_module, "LearningRun", StandInRun)
    lines = []
    with Workers(1) as workers:
        summary = seeds_module.learn_seeds(SHORT, [0, 1, 2], tmp_path, LearningSettings(), workers,
                                           progress=lines.append)
    by_seed = {run["seed"]: run for run in summary["seeds"]}
    assert by_seed[1]["converged"] is False and by_seed[1]["final_hg"] is None
    assert by_seed[1]["stopped"] == FAILED_DEMONSTRATION
    assert any(line.startswith("seed  1: cannot learn: ") for line in lines)
    assert [by_seed[s]["trials_to_convergence"] for s in (0, 2)] == [3, 5]
    assert summary["trials_to_convergence"]["converged"] == 2 and summary["trials_to_convergence"]["seeds"] == 3
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    assert (tmp_path / "trials_histogram.png").stat().st_size > 0
    assert not (tmp_path / "seed-01" / "result.json").exists() and (tmp_path / "seed-02" / "result.json").exists()
