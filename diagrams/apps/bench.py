"""Speed measurements behind `tooluse bench`. Figures are measured and reported, never asserted."""

import time
from collections.abc import Callable

from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from diagrams.scenario import Scenario
from diagrams.station import MakeStation, hold_posture
from systems.camera_poller import CameraPoller


def _station_with_cameras(scenario: Scenario, with_cameras: bool):
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario))
    if with_cameras:
        rates = {"wrist_camera": scenario.wrist_camera.fps, "global_camera": scenario.global_camera.fps}
        poller = builder.AddNamedSystem("camera_poller", CameraPoller(rates))
        for name in rates:
            builder.Connect(station.GetOutputPort(f"{name}.rgb_image"), poller.GetInputPort(name))
    builder.ExportInput(station.GetInputPort("right_arm.desired_state"), "right_arm.desired_state")
    builder.ExportInput(station.GetInputPort("gripper.position_command"), "gripper.position_command")
    return builder.Build()


def bench_station(scenario: Scenario, duration: float) -> dict:
    """Real-time factor of `duration` simulated seconds of the station holding its posture, with both cameras
    rendered at their rates and without cameras."""
    rows = {}
    for name, with_cameras in (("with_cameras", True), ("without_cameras", False)):
        diagram = _station_with_cameras(scenario, with_cameras)
        simulator = Simulator(diagram)
        context = simulator.get_mutable_context()
        hold_posture(diagram, context, scenario)
        simulator.Initialize()
        start = time.perf_counter()
        simulator.AdvanceTo(duration)
        wall = time.perf_counter() - start
        rows[name] = {"simulated_s": duration, "wall_s": wall, "real_time_factor": duration / wall}
    return rows


def bench_episode(scenario: Scenario) -> dict:
    """Wall time and real-time factor of one teacher episode of the whole diagram."""
    from diagrams.experiments.episode import EpisodeRun
    from diagrams.experiments.teacher import tool_chooser

    outcome = EpisodeRun(scenario, choose=tool_chooser(scenario, None)).run()
    return {"result": outcome.result, "simulated_s": outcome.simulated_s, "wall_s": outcome.wall_s,
            "real_time_factor": outcome.simulated_s / outcome.wall_s,
            "actions": {a.name: round(a.end - a.start, 3) for a in outcome.actions}}


def run_benchmarks(scenario: Scenario, duration: float, parts: list[str],
                   done: Callable[[str], None] = lambda part: None) -> dict:
    """The figures of the parts asked for; `done(part)` is called as each part is measured."""
    from diagrams.apps.bench_abstract import bench_abstract_layer
    from diagrams.apps.bench_perception import bench_perception
    from diagrams.apps.bench_workers import bench_workers

    measures = {"station": ("station", lambda: bench_station(scenario, duration)),
                "perception": ("perception", lambda: bench_perception(scenario)),
                "abstract": ("abstract_layer", bench_abstract_layer),
                "episode": ("episode", lambda: bench_episode(scenario)),
                "workers": ("workers", lambda: bench_workers(scenario, duration))}
    figures = {}
    for part in (p for p in measures if p in parts):
        key, measure = measures[part]
        figures[key] = measure()
        done(part)
    return figures


def report_lines(figures: dict) -> list[str]:
    lines = []
    for name, row in figures.get("station", {}).items():
        lines.append(f"station {name:<16} {row['simulated_s']:6.1f} s simulated in {row['wall_s']:7.2f} s wall "
                     f"-> real-time factor {row['real_time_factor']:.3f}")
    for camera, row in figures.get("perception", {}).items():
        lines.append(f"perception {camera:<14} detection {row['detect_ms']:6.1f} ms/frame, render + detection "
                     f"{row['render_and_detect_ms']:6.1f} ms/frame ({row['objects_seen']} objects)")
    abstract = figures.get("abstract_layer")
    if abstract:
        for key in ("translator_update", "plan", "primitive_goal"):
            row = abstract[key]
            lines.append(f"abstract layer {key:<17} median {row['median_us']:8.0f} us, p90 {row['p90_us']:8.0f} us")
    episode = figures.get("episode")
    if episode:
        lines.append(f"teacher episode: {episode['result']}, {episode['simulated_s']:.2f} s simulated in "
                     f"{episode['wall_s']:.1f} s wall -> real-time factor {episode['real_time_factor']:.3f}")
    for row in figures.get("workers", {}).values():
        lines.append(f"workers {row['workers']}: {row['episodes']} episodes of at most {row['time_limit_s']:g} s "
                     f"simulated in {row['wall_s']:.1f} s wall -> {row['episodes_per_minute']:.2f} episodes/minute")
    return lines
