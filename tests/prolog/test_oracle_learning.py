"""Algorithm 2 against a physics oracle (oracle_learning.pl beside this file), without a simulation: trials to
convergence over seeds 0-19 with K = 3, on layouts whose facts come from the default scenario, its tool sets and
diagrams/scene_geometry.py."""

import dataclasses as dc
from pathlib import Path
from statistics import median_low

import pytest
from pydrake.common.yaml import yaml_load_typed

from diagrams.scenario import MODELS_DIR, ToolSet
from diagrams.scenario_loading import LoadScenario, resolve_path
from diagrams.scene_geometry import cube_pose, tool_parts, tube_footprint, tube_inner, world_box
from systems.messages import Term
from systems.prolog_engine import Var, engine
from systems.translator import BAXTER_GRIPPER

HARNESS = Path(__file__).with_name("oracle_learning.pl")
SEEDS = range(20)
TARGET_HG = ("tool_pose(Handle, Hook, Cube, Tube) :-\n    attached_end(Handle, Hook, back),\n    "
             "attached_side(Handle, Hook, Side),\n    in_tube_side(Cube, Tube, Side).\n")


def box(corners) -> Term:
    return Term("box", tuple(float(c) for c in corners))


def oracle_layout(scenario_file: Path = MODELS_DIR / "scenarios" / "default.yaml") -> list[Term]:
    """The layout facts of oracle_learning.pl: the scenario's tube, its cube against either wall at every depth to
    the millimetre, Baxter's gripper, every shape of its tool sets (in the sets' order, each by name), its tools'
    places and shapes and the teacher's shape."""
    scenario = LoadScenario(scenario_file)
    tube, cube = scenario.tube, scenario.cube
    if tube.yaw_deg != 0 or any(placement.yaw_deg != 0 for placement in scenario.tools):
        raise ValueError(f"{scenario_file}: the oracle takes a tube and tools square to W")
    facts = [Term("tube", (box(tube_footprint(tube)), box(tube_inner(tube)))),
             Term("gripper", BAXTER_GRIPPER)]
    half = cube.size / 2
    for side in ("left", "right"):
        for mm in range(round((tube.inner_length - cube.size) * 1000) + 1):
            pose = cube_pose(tube, dc.replace(cube, side=side, depth=mm / 1000))
            facts.append(Term("cube", (side, mm, box(world_box(pose, (-half, -half, half, half))))))
    for entry in scenario.tool_sets:
        shapes = yaml_load_typed(filename=str(resolve_path(entry, scenario_file.parent)), schema=ToolSet).tools
        for name in sorted(shapes):
            facts.append(Term("shape", (name, [box(part) for _, part in tool_parts(shapes[name])])))
    facts += [Term("place", (i, placement.x, placement.y)) for i, placement in enumerate(scenario.tools, 1)]
    teacher = next(p.shape for p in scenario.tools if p.name == scenario.teacher_tool)
    facts.append(Term("scenario", ([placement.shape for placement in scenario.tools], teacher)))
    return facts


@pytest.fixture(scope="module")
def layout():
    engine().load(HARNESS)
    return oracle_layout()


def learning_run(layout, family: str, seed: int) -> Term:
    """run(Trials, Converged, HgText, Untested, Log) of oracle_learning:learning_run/5, with K = 3."""
    return engine().once("oracle_learning:learning_run", layout, family, seed, 3, Var("Run"))["Run"]


def test_the_default_scene_converges_to_the_physics_in_few_trials(layout):
    runs = [learning_run(layout, "default_scene", seed).args for seed in SEEDS]
    assert all(converged == "true" for _, converged, _, _, _ in runs)
    assert all(hg == TARGET_HG for _, _, hg, _, _ in runs)
    assert median_low(trials for trials, _, _, _, _ in runs) <= 10


def test_layouts_of_both_tool_sets_converge_to_the_whole_concept(layout):
    # every hooked tool, held by the end its hook is nearer, has its hook at the front: so every layout can show
    # that the hook goes at the back, as it can show the side
    runs = [learning_run(layout, "tool_sets", seed).args for seed in SEEDS]
    assert all(converged == "true" for _, converged, _, _, _ in runs)
    assert all(hg == TARGET_HG for _, _, hg, _, _ in runs)
    assert median_low(trials for trials, _, _, _, _ in runs) <= 10


def test_a_learning_run_is_deterministic(layout):
    assert learning_run(layout, "tool_sets", 7) == learning_run(layout, "tool_sets", 7)
