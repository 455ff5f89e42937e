"""The report pages: what they say about a learning run, an evaluation (of one model and of several), a multi-seed
run and a design, and, in headless Chromium at 1280 x 800, that each loads without errors, fits the window, shows
its images, reads no None, NaN, ? or raw JSON, shows the solver's pose as result.json has it and plots a marker per
episode; and that a recorded Meshcat replay shows the scene.

The runs are real ones of the current code, recorded in data/ (data/README.md says how each was made):
- learn/, `tooluse learn --scenario models/scenarios/short.yaml --seed 0 --trials 8`;
- evaluation/, its hypothesis on 4 layouts of models/scenarios/unseen.yaml (seed 1), 3 of them failures;
- seeds/, `tooluse learn --scenario models/scenarios/short.yaml --seeds 0-1 --trials 8`;
- evaluation_models/, the two seeds' hypotheses on the first 2 of those layouts;
- design/, `tooluse design` of learn/'s hypothesis on models/scenarios/design.yaml.
The replay test records one short episode of its own."""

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
from diagrams.experiments.learning import DEMONSTRATION
from diagrams.experiments.teacher import tool_chooser
from diagrams.scenario import MODELS_DIR
from diagrams.scenario_loading import LoadScenario
from systems.action_display import ACTION_COLORS

from support.browser import console_errors, headless_chromium, open_page, page_checks, screenshot, wait_for

DATA = Path(__file__).parent / "data"
KINDS = ("learn", "evaluation", "evaluation_models", "seeds", "design")
FILES = {"learn": "result.json", "evaluation": "evaluation.json", "evaluation_models": "evaluation.json",
         "seeds": "summary.json", "design": "design.json"}


def run_dir(tmp_path: Path, kind: str, edit=None) -> Path:
    """A copy of a recorded run's folder; `edit(data)` changes its JSON file first."""
    directory = tmp_path / kind
    shutil.copytree(DATA / kind, directory)
    if edit is not None:
        path = directory / FILES[kind]
        data = json.loads(path.read_text())
        edit(data)
        path.write_text(json.dumps(data))
    return directory


def page_of(tmp_path: Path, kind: str, edit=None) -> str:
    return write_report(run_dir(tmp_path, kind, edit))[-1].read_text()


def section(page: str, start: str, end: str = "</article>") -> str:
    return page.split(start, 1)[1].split(end, 1)[0]


def header_html(page: str) -> str:
    return section(page, '<header class="page">', "</header>")


def text_of(html: str) -> str:
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", " ", html))


def test_literals_are_read_from_the_prolog_text():
    assert literals("tool_pose(_Handle, _Hook, _Cube, _Tube).") == []
    assert literals("tool_pose(Handle, Hook, Cube, Tube) :-\n    attached_end(Handle, Hook, back),\n"
                    "    in_tube_side(Cube, Tube, Side).") == ["attached_end(Handle, Hook, back)",
                                                             "in_tube_side(Cube, Tube, Side)"]
    assert literals("p(X) :- q(X, [a, b]), r(f(X, Y), Y).") == ["q(X, [a, b])", "r(f(X, Y), Y)"]


# -- the learning page -------------------------------------------------------------------------------------------

def test_the_learning_page_leads_with_the_outcome_and_the_final_hypothesis(tmp_path):
    page = page_of(tmp_path, "learn")
    result = json.loads((DATA / "learn" / "result.json").read_text())
    assert result["summary"]["trials_to_convergence"] == 5 and "converged" in result
    header = header_html(page)
    assert "Converged after 5 trials (6 examples, the demonstration&#39;s included)." in header
    assert "Not carried out" not in header
    assert "<h2>Summary</h2>" not in page  # the sizes are in the version space's rows
    assert page.index("Final h<sub>g</sub>") < page.index('alt="the learning curve"') < page.index('id="trial_01"')
    assert "attached_end(Handle, Hook, back),\n    attached_side(Handle, Hook, Side)," in section(
        page, "Final h<sub>g</sub>", "</pre>")
    # Trial 5 succeeded with a hook on the right: h_s lost the left side and gained the shared Side; G's two clauses
    # gave way to one, the back end and the shared Side. Trial 2 changed nothing.
    fifth = section(page, '<tr id="vs_trial_05">', "</tr>")
    assert ("<b>positive</b>: tool_3 by its front end (grasp 1) with tool_3_hook_1, cube right 118.0 mm deep"
            in fifth)
    hs, g = fifth.split("<td")[3:5]
    assert '<li class="left">attached_side(Handle, Hook, left)</li>' in hs
    assert '<li class="entered">attached_side(Handle, Hook, Side)</li>' in hs
    assert '<li class="entered">attached_end(Handle, Hook, back)</li>' in g
    assert '<li class="left">in_tube_side(Cube, Tube, left)</li>' in g and "clause 1" not in g
    assert "|h_s| 17 → 15<br>|h_g| 1 → 3<br>G: 2 → 1 clauses" in fifth
    assert text_of(section(page, '<tr id="vs_trial_02">', "</tr>")).count("unchanged") == 2
    # Each attempt: its first look, its choice, the solver's pose in the tube's frame, its plan and outcome.
    first = section(page, '<article class="card trial" id="trial_01">')
    x, y = result["trials"][0]["pose"]["tool_pose_in_tube"]
    assert f'<span class="x">{1000 * x:.1f} mm</span>' in first
    assert f'<span class="y">{1000 * y:+.1f} mm</span>'.replace("-", "−") in first
    assert 'alt="trial_01: the first look, marked"' in first and '<a href="trial_01_selection.png">' in first
    assert ("Chose <b>tool_1</b> with <b>tool_1_hook_1</b>, held by <b class=\"grasp\">its front end (grasp 1)</b>."
            in first)
    assert '<li class="left">beside(tool_1_grasp_1, cube, tube)</li>' in first
    assert "<code>find_tool</code> → <code>grip_tool</code>" in first
    assert "the plan completed but the cube is still in the tube" in first and "Meshcat replay" not in first
    untested = section(page, '<h2 id="untested">', "</ul>")
    assert "<code>fits_across(Hook, Tube)</code>: no candidate violates (every tool" in untested
    assert untested.count("<li>") == len(result["converged"]["untested"])
    assert page.count('src="data:image/png;base64,') == 1 + 6  # the learning curve, the six first looks
    assert "<script" not in page and "http" not in page  # nothing to load


def test_every_clause_of_g_and_the_end_the_hand_held_are_shown(tmp_path):
    """G's two equally small clauses after trial 1, each listed; the grasp of each attempt as the end of the tool
    held, in its card and in its example."""
    result = json.loads((DATA / "learn" / "result.json").read_text())
    assert [len(t["g"]) for t in result["trials"]] == [2, 2, 2, 2, 1]
    page = page_of(tmp_path, "learn")
    g = section(page, '<tr id="vs_trial_01">', "</tr>").split('<td class="g">')[1]
    assert "clause 1 of 2" in g and "clause 2 of 2" in g
    assert g.count('<ul class="literals">') == 2
    assert all(f'<li class="entered">{literal}</li>' in g
               for clause in result["trials"][0]["g"] for literal in literals(clause))
    for trial in result["trials"]:
        end = {"1": "front", "2": "back"}[trial["grasp"][-1]]
        name = f"trial_{trial['trial']:02d}"
        assert f'held by <b class="grasp">its {end} end (grasp {trial["grasp"][-1]})</b>' in section(
            page, f'id="{name}"')
        assert f"{trial['tool']} by its {end} end" in section(page, f'<tr id="vs_{name}">', "</tr>")
        assert "the hand took it by" not in section(page, f'id="{name}"')  # it took the grasp chosen
    assert 'and <b>tool_1_hook_1</b>, held by its front end (grasp 1)' in section(page, f'id="{DEMONSTRATION}"')


def converged_except(result):
    """The run as it would read had trial 3's experiment (tool_1 held by its back end) not been carried out: learning
    converged on every other candidate."""
    result["converged_except"] = {**result.pop("converged"),
                                  "not_carried_out": ["tool_1 (grasp 2) with tool_1_hook_1, cube right 0.118 m"]}
    result["summary"].update(converged=False, trials_to_convergence=None,
                             converged_except=result["converged_except"]["not_carried_out"],
                             not_carried_out=result["converged_except"]["not_carried_out"])


def test_convergence_except_for_experiments_not_carried_out_says_what_was_skipped(tmp_path):
    page = page_of(tmp_path, "learn", converged_except)
    header = text_of(header_html(page))
    assert ("Converged after 5 trials except for 1 experiment that could not be carried out, which counts as not "
            "converged (6 examples, the demonstration's included).") in header.replace("&#39;", "'")
    assert '<ul class="skipped"><li>tool_1 (grasp 2) with tool_1_hook_1, cube right 0.118 m</li></ul>' in page
    assert "None" not in text_of(page)
    untested = section(page, '<h2 id="untested">', "</ul>")
    assert "<code>fits_across(Hook, Tube)</code>: no candidate violates" in untested


def test_a_repeat_an_untried_experiment_and_a_replay_are_shown_where_they_happened(tmp_path):
    def edit(result):
        third = result["trials"][2]
        result["trials"].insert(2, {**third, "label": "repeat", "outcome": "error", "reason": "the tool slipped"})

    directory = run_dir(tmp_path, "learn", edit)
    (directory / "trial_03_repeat_1_selection.png").write_bytes((directory / "trial_03_selection.png").read_bytes())
    (directory / "trial_02.html").write_text("<html></html>")
    page = write_report(directory)[-1].read_text()
    assert '<article class="card trial" id="trial_03">' in page and 'id="trial_03_repeat_1"' in page
    repeat = section(page, 'id="trial_03_repeat_1"')
    assert "Trial 3 (repeat 1)" in repeat and "failure" in repeat
    assert "the tool slipped" in section(page, '<article class="card trial" id="trial_03">')
    assert "no example (repeat: the tool slipped)" in section(page, '<tr id="vs_trial_03">', "</tr>")
    assert "1 repeat after an execution error" in header_html(page)
    assert '<a href="trial_02.html">Meshcat replay</a>' in section(page, 'id="trial_02"')


def test_fields_to_come_are_shown_when_the_result_has_them(tmp_path):
    """Another grasp taken than the one chosen, h_g as a set of clauses at the end, a named task, and fields the
    page does not know: each is shown, readably."""
    def edit(result):
        result["identity"]["task"] = "tube"
        result["trials"][0]["grasp_used"] = "tool_1_grasp_2"
        result["trials"][0]["tested_literal"] = {"literal": "attached_end(Handle, Hook, back)", "weight": 0.5}
        result["summary"]["final_g"] = ["tool_pose(A, B, C, D) :- p(A).", "tool_pose(A, B, C, D) :- q(B)."]

    page = page_of(tmp_path, "learn", edit)
    assert "<h1>Learning · task tube · short.yaml · seed 0</h1>" in page
    final = section(page, "Final h<sub>g</sub>", "<h2>Learning curve")
    assert final.count('<pre class="prolog">') == 2 and "q(B)." in final
    assert "G holds 2 clauses, equally small: a tool satisfies G when it satisfies every one of them." in final
    first = section(page, 'id="trial_01"')
    assert "held by <b class=\"grasp\">its front end (grasp 1)</b>; the hand took it by its back end (grasp 2)" in first
    assert "tool_1 by its back end (grasp 2) with tool_1_hook_1" in section(page, '<tr id="vs_trial_01">', "</tr>")
    assert "<dt>literal</dt><dd>attached_end(Handle, Hook, back)</dd><dt>weight</dt><dd>0.5</dd>" in first


# -- the other pages ---------------------------------------------------------------------------------------------

def test_the_evaluation_page_gives_the_rates_the_failures_and_a_row_per_episode(tmp_path):
    evaluation = json.loads((DATA / "evaluation" / "evaluation.json").read_text())
    page = page_of(tmp_path, "evaluation")
    header = text_of(header_html(page))
    n, successes, possible = evaluation["episodes_run"], evaluation["successes"], evaluation["possible"]
    assert (n, successes, possible) == (4, 1, 4)
    assert "<dt>time limit</dt><dd>60.0 s</dd>" in header_html(page)
    assert "Success rate over all 4 episodes: 25 %, 1 of 4 (Wilson 95 % interval 5–70 %)" in header
    assert ("Success rate over the 4 episodes not proved impossible: 25 %, 1 of 4 (Wilson 95 % interval 5–70 %)"
            in header)
    rows = [section(page, f'<tr id="episode_{e["episode"]}"', "</tr>") for e in evaluation["episodes"]]
    for episode, row in zip(evaluation["episodes"], rows, strict=True):
        assert f'<td class="number depth">{1000 * episode["cube"]["depth"]:.1f} mm</td>' in row
        assert f'<td class="number ways">{episode["ways"]}</td>' in row
        held = {1: "front end (1)", 2: "back end (2)", None: "–"}[episode["grasp"]]
        assert f'<td class="nowrap grasp">{held}</td>' in row
        assert ('src="data:image/png;base64,' in row) == (episode["outcome"] != "success")
    outcomes = {e["outcome"] for e in evaluation["episodes"]}
    assert page.count("<svg") == 1 and page.count('<g id="outcome_') == len(outcomes)
    by_tool = text_of(section(page, '<table class="by-tool">', "</table>"))
    assert "f_shape front end (1) hook_1 1 1 success 1" in by_tool and "no tool chosen – – 3 0 failure 3" in by_tool


def test_the_evaluation_page_gives_each_category_its_count_and_what_it_means(tmp_path):
    """The failures with what a failure is, and each excluded category, though none of the layouts was proved
    impossible, with its count and the file's reason."""
    evaluation = json.loads((DATA / "evaluation" / "evaluation.json").read_text())
    page = page_of(tmp_path, "evaluation")
    rows = {c: text_of(section(page, f'<tr id="category_{c}">', "</tr>")).replace("&#39;", "'")
            for c in ("failure", "no_tool", "unreachable")}
    assert rows["failure"].split()[:3] == ["failure", "3", "the"] and rows["failure"].endswith("1 , 2 , 3 ")
    for item in evaluation["excluded"]:
        row = rows[item["category"]]
        assert f"excluded {item['count']} Left out of the rate over the episodes not proved impossible: " in row
        assert item["reason"] in row
    assert 'id="category_refused"' not in page and 'id="category_success"' not in page


def test_an_evaluation_of_several_models_gives_the_pooled_rates_each_models_and_a_row_per_episode_and_model(
        tmp_path):
    evaluation = json.loads((DATA / "evaluation_models" / "evaluation.json").read_text())
    models, pooled = evaluation["models"], evaluation["pooled"]
    assert [m["hypothesis"] for m in models] == ["seed-00", "seed-01"] and pooled["episodes_run"] == 4
    page = page_of(tmp_path, "evaluation_models")
    header = text_of(header_html(page))
    assert ("2 models × the same 2 layouts, pooled: success rate over all 4 episodes: 50 %, 2 of 4 (Wilson 95 % "
            "interval 15–85 %)") in header
    assert "Success rate over the 4 episodes not proved impossible: 50 %, 2 of 4" in header
    table = section(page, '<table class="models">', "</table>")
    for model in models:
        row = text_of(section(table, f'<td class="nowrap">{model["hypothesis"]}</td>', "</tr>"))
        low, high = model["success_rate_wilson95"]
        assert (f"{100 * model['success_rate']:.0f} %, {model['successes']} of {model['episodes_run']} (Wilson 95 % "
                f"interval {100 * low:.0f}–{100 * high:.0f} %)") in row
        assert f"of {model['possible']}" in row and "success 1, failure 1" in row
    failure = text_of(section(page, '<tr id="category_failure">', "</tr>"))
    assert failure.split()[:4] == ["failure", "1", "1", "2"]
    # A row per episode and model, the layout's cells once per episode, each failure's own first look.
    episodes = section(page, '<table class="episodes">', "</table>")
    assert episodes.count('<td class="nowrap model">') == 4 and episodes.count('rowspan="2"') == 6 * 2
    for m, model in enumerate(models):
        for e in model["episodes"]:
            look = f"model_{m:02d}_episode_{e['episode']:03d}_first_look.png"
            assert (f'<a href="{look}">' in episodes) == (e["outcome"] != "success")
    assert page.count('<g id="outcome_') == len({e["outcome"] for m in models for e in m["episodes"]})


def test_the_multi_seed_page_groups_the_seeds_by_their_h_g_and_links_their_pages(tmp_path):
    summary = json.loads((DATA / "seeds" / "summary.json").read_text())
    directory = run_dir(tmp_path, "seeds")
    written = write_report(directory)
    assert written == [directory / s["folder"] / "report.html" for s in summary["seeds"]] + [directory / "report.html"]
    page = written[-1].read_text()
    assert "Converged in 2 of 2 seeds; trials to convergence: 5 in every one." in page
    assert all(f'<a href="{s["folder"]}/report.html">seed {s["seed"]}</a>' in page for s in summary["seeds"])
    groups = page.count('<div class="group">')
    assert groups == len({tuple(" ".join(c.split()) for c in s["final_g"]) for s in summary["seeds"]}) == 1
    assert page.count('src="data:image/png;base64,') == 1
    for row in summary["seeds"]:
        cells = section(page, f'<tr><td class="number">{row["seed"]}</td>', "</tr>")
        assert "<td>converged</td>" in cells
        untested = section(cells, '<td class="untested">', "</td>")
        assert f"<summary>{len(row['untested'])} literals</summary>" in untested
        assert all(f"<li>{u['literal']}<br>" in untested for u in row["untested"])
        assert '<td class="skipped">–</td>' in cells and not row["not_carried_out"]


def test_a_seed_that_converged_except_for_what_it_could_not_carry_out_says_so(tmp_path):
    def edit(summary):
        seed = summary["seeds"][1]
        skipped = ["tool_1 (grasp 2) with tool_1_hook_1, cube right 0.119 m"]
        seed.update(converged=False, trials_to_convergence=None, converged_except=skipped, not_carried_out=skipped)
        summary["trials_to_convergence"].update(converged=1, median=5.0, q1=5.0, q3=5.0)

    page = page_of(tmp_path, "seeds", edit)
    assert ("Converged in 1 of 2 seeds (1 more converged except for experiments not carried out, which counts as "
            "not converged); trials to convergence: 5 in every one.") in page
    cells = section(page, '<tr><td class="number">1</td>', "</tr>")
    assert "<td>converged except for 1 experiment not carried out: not converged</td>" in cells
    assert ('<td class="skipped"><ul><li>tool_1 (grasp 2) with tool_1_hook_1, cube right 0.119 m</li></ul></td>'
            in cells)
    assert '<td class="number">–</td>' in cells  # no trials to convergence


def test_the_design_page_shows_the_tool_its_stl_its_constraints_and_the_test(tmp_path):
    design = json.loads((DATA / "design" / "design.json").read_text())
    page = page_of(tmp_path, "design")
    assert "The printed tool's test episode: <span class=\"outcome success\">success</span>" in page
    assert f"<dt>handle length</dt><dd>{1000 * design['tool']['handle_length']:.1f} mm</dd>" in page
    stl = section(page, "<h3>tool.stl</h3>", "</dl>")
    assert "<dt>triangles</dt><dd>20</dd>" in stl and "261.9 × 64.6 × 15.0 mm" in stl
    constraints = section(page, '<ol class="constraints">', "</ol>")
    assert constraints.count("<li") == len(design["constraints"])
    assert "✓ <code>learned(attached_side(handle, hook, right)) (a literal of h_g)</code>" in constraints
    assert 'alt="the designed tool and its place in the tube"' in page and "<code>pull_cube</code>" in page
    outcome = json.loads((DATA / "design" / "outcome.json").read_text())
    grip = next(a for a in outcome["actions"] if a["name"] == "grip_tool")
    assert grip["args"] == ["tool_3", "tool_3_grasp_1"]
    assert "<td><code>grip_tool</code></td><td><code>tool_3, tool_3_grasp_1 (its front end)</code></td>" in page


def test_a_folder_without_a_run_is_a_clear_error(tmp_path):
    with pytest.raises(ReportError, match="holds no summary.json, result.json, evaluation.json or design.json"):
        write_report(tmp_path)
    (tmp_path / "result.json").write_text("{not json")
    with pytest.raises(ReportError, match=r"result.json cannot be read as JSON"):
        write_report(tmp_path)
    result = subprocess.run([sys.executable, "-m", "diagrams.apps.cli", "report", str(tmp_path / "nothing")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "tooluse report: error:" in result.stderr and "is not a directory" in result.stderr


# -- in a browser --------------------------------------------------------------------------------------------------

def seed_converged_except(summary):
    """The multi-seed run as it would read had seed 1 not carried out one experiment (see converged_except)."""
    skipped = ["tool_1 (grasp 2) with tool_1_hook_1, cube right 0.119 m"]
    summary["seeds"][1].update(converged=False, trials_to_convergence=None, converged_except=skipped,
                               not_carried_out=skipped)
    summary["trials_to_convergence"].update(converged=1)


# The pages the browser opens: each recorded run's, and runs that end otherwise (the recorded ones, edited).
PAGES = {**{kind: (kind, None) for kind in KINDS}, "learn, converged except": ("learn", converged_except),
         "seeds, converged except": ("seeds", seed_converged_except)}


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """Each page of PAGES, written into a copy of its run's folder."""
    pages = {}
    for name, (kind, edit) in PAGES.items():
        root = tmp_path_factory.mktemp(kind)
        pages[name] = write_report(run_dir(root, kind, edit))[-1]
    return pages


@pytest.fixture(scope="module")
def checked(pages):
    """What headless Chromium at 1280 x 800 finds on each page, with the learning page's poses and the evaluation
    plots' markers."""
    found = {}
    with headless_chromium(1280, 800) as browser:
        for name, path in pages.items():
            open_page(browser, path)
            found[name] = page_checks(browser)
            if name == "learn":
                found["poses"] = browser.execute_script(
                    "return [...document.querySelectorAll('article.trial')].map(a => { const p = "
                    "a.querySelector('p.pose'); return [a.id, p && p.dataset.frame, p && p.querySelector('.x')"
                    ".textContent, p && p.querySelector('.y').textContent]; });")
            if name.startswith("evaluation"):
                # Each marker is a link (the marker a path or a use of one) to the row of its episode.
                found[name]["markers"] = browser.execute_script(
                    "return [...document.querySelectorAll('.plot svg g[id^=\"outcome_\"] a')].map(a => { const id = "
                    "a.getAttribute('xlink:href').slice(1); return [id, document.getElementById(id) !== null]; });")
            found[name]["errors"] = console_errors(browser)
    return found


@pytest.mark.parametrize("name", PAGES)
def test_each_page_fits_the_window_shows_its_images_and_reads_well(name, checked):
    page = checked[name]
    assert page["errors"] == []
    assert page["scroll_width"] <= page["inner_width"] == 1280, "the page scrolls sideways"
    assert page["images"] and all(width > 0 for _, width in page["images"]), page["images"]
    text = page["text"]
    for word in ("None", "NaN", "undefined", "null"):
        assert not re.search(rf"\b{word}\b", text), word
    assert "?" not in text
    assert not re.search(r'\{\s*"', text) and not re.search(r'"\w+"\s*:', text), "raw JSON on the page"
    assert not re.search(r"\d\.\d{4,}", text), "a number not rounded to what it means"


def test_the_learning_page_shows_the_solvers_pose_as_the_result_has_it(checked):
    result = json.loads((DATA / "learn" / "result.json").read_text())
    expected = [[f"trial_{t['trial']:02d}", "tube", f"{1000 * t['pose']['tool_pose_in_tube'][0]:.1f} mm",
                 f"{1000 * t['pose']['tool_pose_in_tube'][1]:+.1f} mm"] for t in result["trials"]]
    shown = [[name, frame, x.replace("−", "-"), y.replace("−", "-")] for name, frame, x, y in checked["poses"]]
    assert shown == expected


@pytest.mark.parametrize("kind", ["evaluation", "evaluation_models"])
def test_the_evaluation_plot_has_a_marker_per_episode_and_model(kind, checked):
    evaluation = json.loads((DATA / kind / "evaluation.json").read_text())
    models = evaluation.get("models", [evaluation])
    markers = checked[kind]["markers"]
    assert len(markers) == sum(len(m["episodes"]) for m in models) > 0
    assert sorted(markers) == sorted([f"episode_{e['episode']}", True] for m in models for e in m["episodes"])


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """The recorded run's demonstration (the cube against the left wall, the teacher's tool) run again for 1.5
    simulated seconds, recorded: its Meshcat replay, beside the run's files."""
    from pydrake.geometry import Meshcat, MeshcatParams

    directory = run_dir(tmp_path_factory.mktemp("recorded"), "learn")
    demonstration = json.loads((directory / "result.json").read_text())["demonstration"]
    scenario = LoadScenario(MODELS_DIR / "scenarios" / "short.yaml")
    assert (demonstration["cube"], demonstration["tool"]) == ({"side": scenario.cube.side,
                                                               "depth": scenario.cube.depth}, "tool_1")
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    run = EpisodeRun(scenario, choose=tool_chooser(scenario, None), meshcat=meshcat)
    run.run(time_limit=1.5)
    (directory / f"{DEMONSTRATION}.html").write_text(meshcat.StaticHtml())
    write_report(directory)
    return directory


def test_a_recorded_attempt_links_its_replay_and_the_replay_shows_the_scene_and_the_running_action(recorded):
    assert f'<a href="{DEMONSTRATION}.html">Meshcat replay</a>' in section((recorded / "report.html").read_text(),
                                                                          f'id="{DEMONSTRATION}"')
    with headless_chromium(1200, 800) as browser:
        open_page(browser, recorded / f"{DEMONSTRATION}.html")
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
