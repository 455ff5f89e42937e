"""The report page: what it says about a learning run, an evaluation and a multi-seed run, and, in
headless Chromium, that the page and a recorded Meshcat replay load without errors and show what they should.

The learning run is data/short_result.json, the result.json of a real `tooluse learn` of
models/scenarios/short.yaml (seed 0, --trials 6); the browser tests add one real, short recorded episode of
its fourth trial (the cube against the left wall, tool_1)."""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from diagrams.apps.report import ReportError, literals, write_report
from diagrams.experiments.episode import EpisodeRun
from diagrams.experiments.overlay import write_global_overlay
from diagrams.experiments.plots import plot_learning_curve
from diagrams.experiments.randomize import with_cube
from diagrams.experiments.teacher import tool_chooser
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from systems.action_display import ACTION_COLORS

from support.browser import console_errors, headless_chromium, open_page, screenshot, wait_for

RESULT = Path(__file__).parent / "data" / "short_result.json"


def learning_dir(tmp_path: Path, edit=None) -> Path:
    directory = tmp_path / "run"
    directory.mkdir()
    result = json.loads(RESULT.read_text())
    if edit is not None:
        edit(result)
    (directory / "result.json").write_text(json.dumps(result))
    return directory


def rows(page: str) -> list[str]:
    """The trial rows of a learning page, the demonstration's first."""
    body = page.split('<table class="trials">', 1)[1].split("<tbody>", 1)[1].split("</tbody>", 1)[0]
    return re.split(r'<tr id="trial_\w+"><td class="number">', body)[1:]


def test_literals_are_read_from_the_prolog_text():
    assert literals("tool_pose(_Handle, _Hook, _Cube, _Tube).") == []
    assert literals("tool_pose(Handle, Hook, Cube, Tube) :-\n    attached_end(Handle, Hook, back),\n"
                    "    in_tube_side(Cube, Tube, Side).") == ["attached_end(Handle, Hook, back)",
                                                             "in_tube_side(Cube, Tube, Side)"]
    assert literals("p(X) :- q(X, [a, b]), r(f(X, Y), Y).") == ["q(X, [a, b])", "r(f(X, Y), Y)"]


def test_a_learning_page_has_a_row_per_trial_with_what_each_changed(tmp_path):
    directory = learning_dir(tmp_path)
    plot_learning_curve(json.loads(RESULT.read_text()), directory / "learning_curve.png")
    (page_path,) = write_report(directory)
    page = page_path.read_text()
    trials = rows(page)
    assert len(trials) == 1 + len(json.loads(RESULT.read_text())["trials"]) == 6
    # Trial 3 succeeded with a hook on the right: h_s lost the left side and gained the shared Side; h_g gained
    # the back end and the shared Side.
    third = trials[3]
    assert "tool <b>tool_3</b>, hook <b>tool_3_hook_1</b>" in third and "success" in third
    assert '<li class="removed">attached_side(Handle, Hook, left)</li>' in third
    assert '<li class="added">attached_side(Handle, Hook, Side)</li>' in third
    hg = third.split('<div class="hg">', 1)[1]
    assert '<li class="added">attached_end(Handle, Hook, back)</li>' in hg
    assert "h<sub>g</sub>: 1 → 3 literals" in hg
    # A trial that changed nothing marks nothing.
    assert 'class="added"' not in trials[5] and 'class="removed"' not in trials[5]
    assert "no image of the first look" in trials[1]  # none in this folder
    assert page.count('src="data:image/png;base64,') == 1  # the learning curve, embedded
    assert "none recorded" in page
    assert "attached_end(Handle, Hook, back)," in page.split("<h2>Final hypothesis</h2>", 1)[1]
    assert "<script" not in page and "http" not in page  # nothing to load


def test_a_repeated_trial_has_a_row_per_attempt_named_as_the_learning_loop_names_its_files(tmp_path):
    def edit(result):
        third = result["trials"][2]
        result["trials"].insert(2, {**third, "label": "repeat", "outcome": "error", "reason": "the tool slipped"})

    directory = learning_dir(tmp_path, edit)
    (directory / "trial_03_repeat_1_selection.png").write_bytes(
        cv2.imencode(".png", np.zeros((6, 8, 3), np.uint8))[1].tobytes())
    page = write_report(directory)[-1].read_text()
    assert '<tr id="trial_03">' in page and '<tr id="trial_03_repeat_1">' in page
    repeat = page.split('<tr id="trial_03_repeat_1">', 1)[1].split("<tr id=", 1)[0]
    assert "repeat 1" in repeat and "success" in repeat and 'alt="trial_03_repeat_1: the first look' in repeat
    assert "the tool slipped" in page.split('<tr id="trial_03">', 1)[1].split("<tr id=", 1)[0]


def test_fields_the_page_does_not_know_are_shown_as_they_are(tmp_path):
    def edit(result):
        result["trials"][0]["tested_literal"] = "attached_end(Handle, Hook, back)"
        result["summary"]["untested"] = ["narrower(Hook, Tube): no tool at hand is wider"]

    page = write_report(learning_dir(tmp_path, edit))[-1].read_text()
    assert "tested_literal" in rows(page)[1] and "untested" in page and "no tool at hand is wider" in page


def test_an_evaluation_page_lists_the_episodes_and_the_success_rate(tmp_path):
    evaluation = {"hypothesis": "runs/learn-seed0/hypothesis.pl", "successes": 1, "success_rate": 0.5,
                  "wilson_95": [0.09, 0.91],
                  "episodes": [{"episode": 0, "cube": "left", "depth": 0.05, "tool": "tool_2", "hook": "tool_2_hook_1",
                                "outcome": "success", "reason": "the cube left the tube", "shape": "hook_left_back"},
                               {"episode": 1, "cube": "right", "tool": None, "outcome": "error",
                                "reason": "no tool to select"}]}
    (tmp_path / "evaluation.json").write_text(json.dumps(evaluation))
    page = write_report(tmp_path)[-1].read_text()
    assert "success rate <b>1/2</b> (50 %)" in page
    assert "tool_2_hook_1" in page and "no tool to select" in page
    assert "<th>shape</th>" in page and "hook_left_back" in page and "wilson_95" in page


def test_a_multi_seed_page_shows_the_distribution_and_links_each_seeds_page(tmp_path):
    (tmp_path / "seed-00").mkdir()
    shutil.copy(RESULT, tmp_path / "seed-00" / "result.json")
    (tmp_path / "seed-01").mkdir()  # still running: no result yet
    histogram = np.full((120, 200, 3), 255, np.uint8)
    cv2.rectangle(histogram, (20, 40), (60, 110), (40, 90, 200), -1)
    cv2.imwrite(str(tmp_path / "trials_histogram.png"), histogram)
    summary = {"scenario": "models/scenarios/short.yaml",
               "seeds": [{"seed": 0, "folder": "seed-00", "converged": True, "trials_to_convergence": 5,
                          "final_hs": "tool_pose(A, B, C, D) :- p(A).", "final_hg": "tool_pose(A, B, C, D) :- q(B).",
                          "wall_s": 191.0},
                         {"seed": 1, "converged": False, "trials_to_convergence": None, "final_hs": None,
                          "final_hg": None, "wall_s": None}],
               "distribution": {"median": 5.0, "min": 5, "max": 5, "q1": 5.0, "q3": 5.0}}
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    written = write_report(tmp_path)
    assert written == [tmp_path / "seed-00" / "report.html", tmp_path / "report.html"]
    page = written[-1].read_text()
    assert '<a href="seed-00/report.html">seed-00</a>' in page and "seed-01" in page
    assert "<th>median</th><td>5</td>" in page and "q3" in page and "191 s" in page
    assert page.count('src="data:image/png;base64,') == 1


def test_a_folder_without_a_run_is_a_clear_error(tmp_path):
    with pytest.raises(ReportError, match="holds no result.json, evaluation.json or summary.json"):
        write_report(tmp_path)
    (tmp_path / "result.json").write_text("{not json")
    with pytest.raises(ReportError, match=r"result.json cannot be read as JSON"):
        write_report(tmp_path)
    result = subprocess.run([sys.executable, "-m", "diagrams.apps.cli", "report", str(tmp_path / "nothing")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "tooluse report: error:" in result.stderr and "is not a directory" in result.stderr


# -- in a browser ----------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """The fixture run's folder with its learning curve, and trial 4 run again for 1.5 simulated seconds,
    recorded: its Meshcat replay and its first look, written as the learning loop writes them."""
    from pydrake.geometry import Meshcat, MeshcatParams

    directory = learning_dir(tmp_path_factory.mktemp("recorded"))
    result = json.loads(RESULT.read_text())
    plot_learning_curve(result, directory / "learning_curve.png")
    fourth = result["trials"][3]
    assert (fourth["trial"], fourth["tool"], fourth["cube"]["side"]) == (4, "tool_1", "left")
    scenario = with_cube(LoadScenario(MODELS_DIR / "scenarios" / "short.yaml"), "left", fourth["cube"]["depth"])
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, "tool_1"), meshcat=meshcat)
    run.run(time_limit=1.5)
    (directory / "trial_04.html").write_text(meshcat.StaticHtml())
    write_global_overlay(directory / "trial_04_selection.png", run.first_image, run.first_look[0].objects, scenario,
                         run.choice.tool)
    write_report(directory)
    return directory


def test_the_page_loads_without_errors_and_its_images_show(recorded):
    with headless_chromium() as browser:
        open_page(browser, recorded / "report.html")
        sizes = wait_for(lambda: browser.execute_script(
            "const images = [...document.images];"
            "return images.every(i => i.complete) ? images.map(i => [i.alt, i.naturalWidth, i.naturalHeight]) : null;"))
        assert console_errors(browser) == []
    assert sizes is not None, "the images did not finish loading"
    assert [alt for alt, _, _ in sizes] == ["trial_04: the first look, marked", "the learning curve"]
    assert all(width > 0 and height > 0 for _, width, height in sizes), sizes
    assert sizes[0][1:] == [800, 600]  # the global camera's whole image


def test_the_replay_shows_the_scene_and_the_running_actions_name(recorded):
    with headless_chromium(1200, 800) as browser:
        open_page(browser, recorded / "trial_04.html")
        assert wait_for(lambda: browser.execute_script("return document.querySelector('canvas') !== null"))
        # The recording is 1.5 s long and plays from the start: find_tool runs from 0.1 s on.
        wait_for(lambda: near(screenshot(browser), ACTION_COLORS["find_tool"]) > 800, timeout=30)
        pixels = screenshot(browser)
        errors = console_errors(browser)
    assert errors == []
    grey = pixels.mean(axis=2)
    assert grey.std() > 20, "the canvas is blank"
    baxter_red = (pixels[..., 0] > 150) & (pixels[..., 1] < 60) & (pixels[..., 2] < 60)
    assert baxter_red.sum() > 5000, "Baxter is not in view"
    assert near(pixels, ACTION_COLORS["find_tool"]) > 800, "the sign with the running action's name is not shown"


def near(pixels: np.ndarray, color) -> int:
    """How many pixels have the hue of the Rgba colour, strongly: the browser renders the sign's texture
    through its colour management, so its pixels keep the hue but not the exact values."""
    rgb = np.uint8([[[round(255 * c) for c in (color.r(), color.g(), color.b())]]])
    hue = int(cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)[0, 0, 0])
    hsv = cv2.cvtColor(pixels, cv2.COLOR_RGB2HSV).astype(int)
    distance = np.minimum(np.abs(hsv[..., 0] - hue), 180 - np.abs(hsv[..., 0] - hue))  # OpenCV's hue is 0..179
    return int(((distance < 6) & (hsv[..., 1] > 110) & (hsv[..., 2] > 120)).sum())
