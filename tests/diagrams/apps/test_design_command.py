"""`tooluse design`: the printed tool takes the cube out by physics with the cube against each wall,
a table that already holds a good tool gets nothing designed, and bad flags, files and scenes give one clear
line. The cube against the left wall is the second full episode: marked slow (pytest -m slow runs it)."""

import json
import subprocess
import sys

import cv2
import pytest
import trimesh

from diagrams.scenario import MODELS_DIR

from support.hypotheses import SHORT_HYPOTHESIS

HYPOTHESIS = str(SHORT_HYPOTHESIS)
SCENARIOS = MODELS_DIR / "scenarios"


def tooluse(*args):
    return subprocess.run([sys.executable, "-m", "diagrams.apps.cli", *args], capture_output=True, text=True,
                          timeout=600)


@pytest.mark.parametrize("scenario, side, record", [
    ("design.yaml", "right", True),
    pytest.param("design_left.yaml", "left", False, marks=pytest.mark.slow),
])
def test_the_printed_tool_takes_the_cube_out_by_physics(scenario, side, record, tmp_path):
    out = tmp_path / "design"
    result = tooluse("design", "--hypothesis", HYPOTHESIS, "--scenario", str(SCENARIOS / scenario), "--out",
                     str(out), "--duration", "30", *(["--record"] if record else []))
    assert result.returncode == 0, result.stdout + result.stderr
    assert f"hook on the {side} at the back" in result.stdout
    outcome = json.loads((out / "outcome.json").read_text())
    assert outcome["result"] == "success" and outcome["tool"]  # the judge read the cube's pose in the plant
    assert outcome["cube_end"][0] < 0.60  # in front of the tube's mouth
    assert [a["name"] for a in outcome["actions"]][:3] == ["find_tool", "grip_tool", "position_tool"]
    design = json.loads((out / "design.json").read_text())
    assert design["tool"]["hook_side"] == side and design["outcome"] == "success"
    constraints = {c["constraint"]: c["met"] for c in design["constraints"]}
    assert list(constraints)[0] == "least_width(handle) (every part at least 12 mm wide)"
    assert constraints[f"learned(attached_side(handle, hook, {side})) (a literal of h_g)"]
    assert trimesh.load(out / "tool.stl", file_type="stl").is_watertight
    assert cv2.imread(str(out / "design.png")) is not None
    assert "at: 0.006" in (out / "tool.yaml").read_text()  # the 12 mm hook flush with the handle's back end
    assert (out / "replay.html").exists() == record
    assert f"wrote {out / 'report.html'}" in result.stdout


def test_nothing_is_designed_when_a_tool_on_the_table_satisfies_h_g(tmp_path):
    result = tooluse("design", "--hypothesis", HYPOTHESIS, "--scenario", str(SCENARIOS / "short.yaml"), "--out",
                     str(tmp_path))
    assert result.returncode == 3, result.stderr
    assert "nothing to design: tool_1 (tool_a) on the table satisfies h_g" in result.stdout
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, words", [
    (["--scenario", "x.yaml", "--out", "/tmp/x"], ["--hypothesis"]),
    (["--hypothesis", "no_such.pl", "--scenario", str(SCENARIOS / "design.yaml"), "--out", "/tmp/tooluse-design"],
     ["--hypothesis", "no_such.pl", "does not exist"]),
    (["--hypothesis", HYPOTHESIS, "--scenario", "no_such.yaml", "--out", "/tmp/tooluse-design"],
     ["no_such.yaml", "does not exist"]),
    (["--hypothesis", HYPOTHESIS, "--scenario", str(SCENARIOS / "design.yaml"), "--out", "/tmp/x",
      "--duration", "-1"], ["--duration", "-1"]),
    (["--hypothesis", str(SCENARIOS / "design.yaml"), "--scenario", str(SCENARIOS / "design.yaml"), "--out",
      "/tmp/tooluse-design"], ["--hypothesis"]),
])
def test_bad_flags_and_files_give_one_clear_line(args, words):
    result = tooluse("design", *args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    error = result.stderr.strip().splitlines()[-1]  # after argparse's usage, if any
    assert error.startswith("tooluse design: error: ")
    for word in words:
        assert word in error


def test_a_tube_perception_cannot_see_is_one_clear_line(tmp_path):
    narrow = tmp_path / "narrow.yaml"
    narrow.write_text((SCENARIOS / "design.yaml").read_text().replace("inner_width: 0.12", "inner_width: 0.065"))
    result = tooluse("design", "--hypothesis", HYPOTHESIS, "--scenario", str(narrow), "--out", str(tmp_path / "o"))
    assert result.returncode == 2
    assert result.stderr.strip() == "tooluse design: error: perception: no tube found in the global camera's image"
