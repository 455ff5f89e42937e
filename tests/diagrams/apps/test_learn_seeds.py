"""Learning in separate processes: `tooluse learn --seed 1` in one process and `tooluse learn
--seeds 0-1 --workers 2` in another (each seed in a Ray worker), the scenario given by an absolute path to one and
by a relative path to the other, write the same result.json for seed 1, byte for byte, with no absolute path in
it; the multi-seed run writes each seed's folder, summary.json and the histogram. One trial per seed on the short
scenario."""

import json
import shutil
import subprocess
import sys

import pytest

from diagrams.scenario import MODELS_DIR

ROOT = MODELS_DIR.parent
SHORT = MODELS_DIR / "scenarios" / "short.yaml"
ONE_TRIAL = ["--trials", "1", "--successes", "1"]


def learn(*args, cwd):
    return subprocess.Popen([sys.executable, "-m", "diagrams.apps.cli", "learn", *ONE_TRIAL, *args], cwd=cwd,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finished(process) -> str:
    stdout, stderr = process.communicate(timeout=900)
    assert process.returncode == 0, stderr
    return stdout


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    single, several = tmp_path_factory.mktemp("single"), tmp_path_factory.mktemp("several")
    # One after the other: at most two simulations at once on the shared machine.
    one = finished(learn("--scenario", str(SHORT), "--seed", "1", "--out", str(single), cwd=single))
    both = finished(learn("--scenario", str(SHORT.relative_to(ROOT)), "--seeds", "0-1", "--workers", "2", "--out",
                          str(several), cwd=ROOT))
    return single, one, several, both


def strings(value):
    if isinstance(value, dict):
        for item in value.values():
            yield from strings(item)
    elif isinstance(value, list):
        for item in value:
            yield from strings(item)
    elif isinstance(value, str):
        yield value


def test_two_learn_processes_write_the_same_result_with_no_absolute_path(runs):
    single, _, several, _ = runs
    text = (single / "result.json").read_bytes()
    assert (several / "seed-01" / "result.json").read_bytes() == text
    assert (several / "seed-01" / "hypothesis.pl").read_bytes() == (single / "hypothesis.pl").read_bytes()
    result = json.loads(text)
    assert result["identity"]["scenario"] == "short.yaml" and len(result["trials"]) == 1
    assert not [s for s in strings(result) if s.startswith("/") or str(ROOT) in s]


def test_a_multi_seed_learn_writes_every_seed_a_summary_and_a_histogram(runs):
    _, _, several, stdout = runs
    summary = json.loads((several / "summary.json").read_text())
    assert [run["seed"] for run in summary["seeds"]] == [0, 1]
    for run in summary["seeds"]:
        folder = several / run["folder"]
        result = json.loads((folder / "result.json").read_text())
        assert run["folder"] == f"seed-{run['seed']:02d}" and result["identity"]["seed"] == run["seed"]
        assert (folder / "hypothesis.pl").is_file() and (folder / "learning_curve.png").stat().st_size > 10_000
        assert run["converged"] == result["summary"]["converged"]
        assert run["trials_to_convergence"] == result["summary"]["trials_to_convergence"]
        assert run["final_hg"] == result["summary"]["final_hg"] and run["final_hs"] == result["summary"]["final_hs"]
        assert run["wall_s"] > 0
    converged = sorted(r["trials_to_convergence"] for r in summary["seeds"] if r["converged"])
    distribution = summary["trials_to_convergence"]
    assert distribution["converged"] == len(converged) and distribution["seeds"] == 2
    if converged:
        assert (distribution["min"], distribution["max"]) == (converged[0], converged[-1])
        assert distribution["median"] == sum(converged) / len(converged)
    assert (several / "trials_histogram.png").stat().st_size > 5_000
    # One line per trial, with its seed: the demonstration and the trial of each seed.
    for seed in (0, 1):
        assert sum(line.startswith(f"seed {seed:2d}: trial") for line in stdout.splitlines()) == 1
        assert sum(line.startswith(f"seed {seed:2d}: demonstration") for line in stdout.splitlines()) == 1


def test_a_multi_seed_learn_in_one_process_resumes_a_finished_seed(runs, tmp_path):
    single, _, _, _ = runs
    out = tmp_path / "seeds"
    shutil.copytree(single, out / "seed-01")
    stdout = finished(learn("--scenario", str(SHORT), "--seeds", "1", "--out", str(out), cwd=tmp_path))
    assert "seed  1: resuming after trial 1" in stdout
    assert (out / "seed-01" / "result.json").read_bytes() == (single / "result.json").read_bytes()
    (run,) = json.loads((out / "summary.json").read_text())["seeds"]
    assert run["final_hg"] == json.loads((single / "result.json").read_text())["summary"]["final_hg"]


def test_a_seed_folder_of_another_run_is_refused_before_anything_runs(runs, tmp_path):
    single, _, _, _ = runs
    out = tmp_path / "seeds"
    shutil.copytree(single, out / "seed-02")  # seed 1's results where seed 2's belong
    result = learn("--scenario", str(SHORT), "--seeds", "2", "--workers", "2", "--out", str(out), cwd=tmp_path)
    stdout, stderr = result.communicate(timeout=300)
    assert result.returncode == 2 and "Traceback" not in stderr
    assert "seed-02" in stderr and "holds another run's results" in stderr and "seed 1" in stderr
    assert not (out / "summary.json").exists()
