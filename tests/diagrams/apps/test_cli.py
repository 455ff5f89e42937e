"""The `tooluse` command line: help, simulate with its outputs, and clear errors for bad flags and files."""

import subprocess
import sys

import cv2
import pytest


def tooluse(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "diagrams.apps.cli", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


@pytest.mark.parametrize("args", [["--help"], ["simulate", "--help"], ["learn", "--help"], ["evaluate", "--help"],
                                  ["report", "--help"], ["bench", "--help"]])
def test_help_is_complete(args):
    result = tooluse(*args)
    assert result.returncode == 0
    assert "usage: tooluse" in result.stdout
    expected = {"--help": ["simulate", "learn", "evaluate", "report", "bench"],
                "simulate": ["--scenario", "--tool", "--duration", "--hold", "--out", "--meshcat", "--record",
                             "--snapshot"],
                "learn": ["--scenario", "--seed", "--seeds", "--out", "--record", "--successes", "--trials",
                          "--workers", "--address"],
                "evaluate": ["--hypothesis", "--scenario", "--episodes", "--seed", "--duration", "--out", "--workers",
                             "--address"],
                "report": ["DIR", "result.json", "summary.json"],
                "bench": ["--scenario", "--duration", "--out", "--only", "workers"]}
    for word in expected[args[0]]:
        assert word in result.stdout


def test_simulate_hold_writes_snapshots_and_a_replay(tmp_path):
    result = tooluse("simulate", "--hold", "--duration", "0.2", "--snapshot", str(tmp_path / "snap"),
                     "--record", str(tmp_path / "replay.html"))
    assert result.returncode == 0, result.stderr
    for camera, shape in (("global_camera", (600, 800, 3)), ("wrist_camera", (400, 640, 3))):
        image = cv2.imread(str(tmp_path / "snap" / f"{camera}.png"))
        assert image is not None and image.shape == shape
    html = (tmp_path / "replay.html").read_text()
    assert html.startswith("<!DOCTYPE html>") or "<html" in html[:200]
    assert len(html) > 100_000  # the recorded animation is inside


@pytest.mark.parametrize("args, words", [
    (["simulate", "--duration", "-1"], ["--duration", "-1"]),
    (["simulate", "--duration", "soon"], ["--duration", "'soon'"]),
    (["simulate", "--scenario", "no_such_file.yaml"], ["no_such_file.yaml", "does not exist"]),
    (["fly"], ["invalid choice", "'fly'"]),
    (["simulate", "--tool", "tool_zz", "--out", "/tmp/tooluse-cli-test"], ["--tool", "'tool_zz'"]),
    (["learn", "--out", "/tmp/x", "--seed", "-3"], ["--seed", "-3"]),
    (["learn"], ["--out"]),
    (["evaluate", "--hypothesis", "no_such.pl", "--episodes", "1"], ["--hypothesis", "no_such.pl"]),
    (["evaluate", "--hypothesis", "no_such.pl", "--workers", "2"], ["--hypothesis", "no_such.pl"]),
    (["evaluate", "--hypothesis", "h.pl", "--workers", "0"], ["--workers", "'0'"]),
    (["evaluate", "--hypothesis", "h.pl", "--address", "somewhere"], ["--address", "HOST:PORT", "'somewhere'"]),
    (["learn", "--out", "/tmp/x", "--seeds", "5-2"], ["--seeds", "'5-2'"]),
    (["learn", "--out", "/tmp/x", "--seeds", "0-3", "--seed", "1"], ["--seed", "not allowed"]),
    (["learn", "--out", "/tmp/tooluse-cli-test-learn", "--workers", "2"], ["--workers", "--seeds A-B"]),
])
def test_bad_flags_give_a_clear_error_without_a_traceback(args, words):
    result = tooluse(*args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    for word in words:
        assert word in result.stderr


def test_a_bad_scenario_is_reported_by_field(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("cube: {depth: 0.5}\n")
    result = tooluse("simulate", "--scenario", str(bad), "--duration", "0.1")
    assert result.returncode == 2
    assert "cube.depth" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize("text, words", [
    ("learned(clause(tool_pose(A, B, C, D), [attached_end(A, B, back)], [])\n",
     ["hypothesis.pl:1:", "Syntax error"]),
    ("nothing(here).\n", ["holds no learned/2 fact", "not a hypothesis file"]),
])
def test_a_bad_hypothesis_file_is_one_line_naming_the_file(tmp_path, text, words):
    path = tmp_path / "hypothesis.pl"
    path.write_text(text)
    result = tooluse("evaluate", "--hypothesis", str(path), "--episodes", "1")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    for word in words:
        assert word in result.stderr


def test_a_learn_folder_that_cannot_be_made_is_one_line(tmp_path):
    (tmp_path / "a_file").write_text("")
    result = tooluse("learn", "--out", str(tmp_path / "a_file" / "run"), "--trials", "1")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert "--out" in result.stderr and "cannot make the folder" in result.stderr
