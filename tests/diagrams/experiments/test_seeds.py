"""A multi-seed learn in this process (no Ray), its learning runs replaced by stand-ins: a seed that cannot learn
(its demonstration failed) is reported with why, and the other seeds still learn and are summarised."""

import json

import diagrams.experiments.seeds as seeds_module
from diagrams.experiments.configurations import Place
from diagrams.experiments.learning import DEMONSTRATION, LearningSettings
from diagrams.experiments.learning_result import Convergence, Demonstration, LearningResult, Trial
from diagrams.experiments.parallel import Workers
from diagrams.experiments.version_space import Bounds, LearningError, Use
from diagrams.scenario import MODELS_DIR
from systems.messages import Term

SHORT = MODELS_DIR / "scenarios" / "short.yaml"
FAILED_DEMONSTRATION = "the demonstration never took the cube out of the tube as the robot saw it"


class StandInRun:
    """A LearningRun that converges after seed + 3 successful trials, except for seed 1, whose demonstration
    fails, and seed 3, which converges only except for an experiment it could not carry out."""

    def __init__(self, scenario, scenario_file, seed, out, settings, record=False, progress=print):
        self.seed, self.out, self.progress = seed, out, progress
        self.identity = {}  # what its result.json says it is

    def run(self) -> LearningResult:
        if self.seed == 1:  # as a real run, it leaves the demonstration's selection image
            (self.out / f"{DEMONSTRATION}_selection.png").write_bytes(b"an image")
            raise LearningError(FAILED_DEMONSTRATION)
        start, learned = Bounds("h_s0.", "h_g0.", 17, 0, ("h_g0.",)), Bounds("h_s.", "h_g.", 15, 3, ("h_g.",))
        place = Place("left", 0.08)
        demonstration = Demonstration(Use("tool_1", "tool_1_grasp_1", "tool_1_hook_1"), place, "success", 9.0, {},
                                      Term("example"), start)
        trials = [Trial(k, place, "positive", "success", "the cube left the tube", learned, example=Term("example"))
                  for k in range(1, self.seed + 4)]
        left_out = ("tool_2 (grasp 2) with tool_2_hook_1, cube left 0.080 m",) if self.seed == 3 else ()
        result = LearningResult({}, demonstration, trials, Convergence((), left_out))
        (self.out / "result.json").write_text(json.dumps(result.to_json()))
        self.progress(f"converged after {len(trials)} trials")
        return result


def test_a_seed_that_cannot_learn_is_reported_and_the_others_go_on(tmp_path, monkeypatch):
    monkeypatch.setattr(seeds_module, "LearningRun", StandInRun)
    lines = []
    with Workers(1) as workers:
        summary = seeds_module.learn_seeds(SHORT, [0, 1, 2, 3], tmp_path, LearningSettings(), workers,
                                           progress=lines.append)
    by_seed = {run["seed"]: run for run in summary["seeds"]}
    assert by_seed[1]["converged"] is False and by_seed[1]["final_hg"] is None
    assert by_seed[1]["stopped"] == FAILED_DEMONSTRATION
    assert any(line.startswith("seed  1: cannot learn: ") for line in lines)
    assert [by_seed[s]["trials_to_convergence"] for s in (0, 2)] == [3, 5]
    assert by_seed[3]["converged"] is False and by_seed[3]["trials_to_convergence"] is None
    assert by_seed[3]["converged_except"] == ["tool_2 (grasp 2) with tool_2_hook_1, cube left 0.080 m"]
    assert by_seed[0]["converged_except"] is None and by_seed[0]["final_g"] == ["h_g."]
    assert summary["trials_to_convergence"]["converged"] == 2 and summary["trials_to_convergence"]["seeds"] == 4
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    assert (tmp_path / "trials_histogram.png").stat().st_size > 0
    assert not (tmp_path / "seed-01" / "result.json").exists() and (tmp_path / "seed-02" / "result.json").exists()
    # The same command again resumes every seed, the one that could not learn too (its folder holds only the
    # demonstration's image): it is tried again.
    lines.clear()
    with Workers(1) as workers:
        again = seeds_module.learn_seeds(SHORT, [0, 1, 2, 3], tmp_path, LearningSettings(), workers,
                                         progress=lines.append)
    assert {run["seed"]: run["stopped"] for run in again["seeds"]}[1] == FAILED_DEMONSTRATION
    assert any(line.startswith("seed  1: cannot learn: ") for line in lines)
