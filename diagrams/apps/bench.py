"""Speed measurements behind `tooluse bench`. Figures are measured and reported, never asserted."""

import concurrent.futures
import multiprocessing
import resource
import time
from collections.abc import Callable

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, EventStatus
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from diagrams.experiments.parallel import scenario_from_text, scenario_text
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


class StationInputLog:
    """The station's two inputs at every step of its plant, read from a simulator's monitor (chained to any
    monitor it has). The monitor sees the context the next step starts from, so these are exactly what the
    plant reads at its steps (times k * time_step, as Drake schedules them; other systems' events fall between,
    some an ulp away). Reading them costs nothing more: they are cached for the plant's step."""

    def __init__(self, simulator: Simulator, station, time_step: float):
        self._station = station
        self._time_step = time_step
        self._chained = simulator.get_monitor()
        self.times: list[float] = []
        self.arm: list[np.ndarray] = []
        self.gripper: list[np.ndarray] = []
        simulator.set_monitor(self._record)

    def _record(self, root_context):
        t = root_context.get_time()
        if t == round(t / self._time_step) * self._time_step and not (self.times and t == self.times[-1]):
            context = self._station.GetMyContextFromRoot(root_context)
            self.times.append(t)
            self.arm.append(self._station.GetInputPort("right_arm.desired_state").Eval(context).copy())
            self.gripper.append(self._station.GetInputPort("gripper.position_command").Eval(context).copy())
        return self._chained(root_context) if self._chained is not None else EventStatus.Succeeded()


def replay_plant_alone(scenario: Scenario, log: StationInputLog, duration: float) -> tuple[float, np.ndarray]:
    """The station alone, cameras unread, driven by the inputs an episode gave it (held from step to step):
    the same scene and the same plant steps without the rest of the diagram. Returns the wall time of
    `duration` simulated seconds and the plant's final state."""
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario))
    for port, values in (("right_arm.desired_state", log.arm), ("gripper.position_command", log.gripper)):
        source = builder.AddSystem(TrajectorySource(PiecewisePolynomial.ZeroOrderHold(
            log.times, np.column_stack(values))))
        builder.Connect(source.get_output_port(), station.GetInputPort(port))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(duration)
    wall = time.perf_counter() - start
    state = station.GetOutputPort("plant.state").Eval(station.GetMyContextFromRoot(simulator.get_context()))
    return wall, state.copy()


def bench_episode(scenario: Scenario) -> dict:
    """One teacher episode of the whole diagram, then the plant alone replaying the inputs the episode gave the
    station: real-time factors of both on the same scene in the same run, and their ratio. `plant_replayed`
    says whether the replay ended in the episode's final plant state bit for bit."""
    from diagrams.experiments.episode import EpisodeRun
    from diagrams.experiments.teacher import tool_chooser

    run = EpisodeRun(scenario, choose=tool_chooser(scenario, None))
    log = StationInputLog(run.simulator, run.diagram.GetSubsystemByName("station"), scenario.plant_config.time_step)
    outcome = run.run()
    station = run.diagram.GetSubsystemByName("station")
    final = station.GetOutputPort("plant.state").Eval(station.GetMyContextFromRoot(run.context)).copy()
    renders = camera_renders(run.diagram, run.context)
    run.close()
    plant_wall, replayed = replay_plant_alone(scenario, log, outcome.simulated_s)
    diagram_rtf, plant_rtf = outcome.simulated_s / outcome.wall_s, outcome.simulated_s / plant_wall
    return {"result": outcome.result, "simulated_s": outcome.simulated_s, "wall_s": outcome.wall_s,
            "real_time_factor": diagram_rtf, "plant_alone_wall_s": plant_wall,
            "plant_alone_real_time_factor": plant_rtf, "diagram_to_plant_ratio": diagram_rtf / plant_rtf,
            "plant_replayed": bool(np.array_equal(final, replayed)),
            "renders": renders, "renders_per_simulated_s": {camera: count / outcome.simulated_s
                                                            for camera, count in renders.items()},
            "actions": {a.name: round(a.end - a.start, 3) for a in outcome.actions}}


def camera_renders(diagram, root_context) -> dict[str, int]:
    """How many times each camera rendered in an episode, counted where the images are read: the detector's and
    the visual servo's looks. Looks of both at one time read one image (the sensor's output is cached in the
    context), so they are one render."""
    detector, servo = diagram.GetSubsystemByName("object_detector"), diagram.GetSubsystemByName("visual_servo")
    looks = detector.looks(detector.GetMyContextFromRoot(root_context))
    wrist = set(looks.wrist_camera) | set(servo.looks(servo.GetMyContextFromRoot(root_context)))
    return {"global_camera": len(set(looks.global_camera)), "wrist_camera": len(wrist)}


def _bench_episode_from_text(text: str) -> dict:
    return bench_episode(scenario_from_text(text))


def bench_episode_process(scenario: Scenario) -> dict:
    """bench_episode in a process of its own, so that its peak resident memory is that of one episode process
    (the bench's own process has built and rendered other stations before)."""
    with concurrent.futures.ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn")) as pool:
        figures = pool.submit(_bench_episode_from_text, scenario_text(scenario)).result()
    figures["peak_memory_mb"] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return figures


def run_benchmarks(scenario: Scenario, duration: float, parts: list[str],
                   done: Callable[[str], None] = lambda part: None) -> dict:
    """The figures of the parts asked for; `done(part)` is called as each part is measured."""
    from diagrams.apps.bench_abstract import bench_abstract_layer
    from diagrams.apps.bench_perception import bench_perception
    from diagrams.apps.bench_workers import bench_workers

    measures = {"station": ("station", lambda: bench_station(scenario, duration)),
                "perception": ("perception", lambda: bench_perception(scenario)),
                "abstract": ("abstract_layer", bench_abstract_layer),
                "episode": ("episode", lambda: bench_episode_process(scenario)),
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
        lines.append(f"plant alone on the episode's inputs: {episode['plant_alone_wall_s']:.1f} s wall -> real-time "
                     f"factor {episode['plant_alone_real_time_factor']:.3f}; whole diagram / plant alone "
                     f"{episode['diagram_to_plant_ratio']:.2f} (same final plant state: {episode['plant_replayed']})")
        lines.append(f"peak resident memory of the episode process: {episode['peak_memory_mb']:.0f} MB")
        rates = episode["renders_per_simulated_s"]
        lines.append(f"renders per simulated second: global camera {rates['global_camera']:.2f}, wrist camera "
                     f"{rates['wrist_camera']:.2f} ({episode['renders']['global_camera']} and "
                     f"{episode['renders']['wrist_camera']} renders)")
    for row in figures.get("workers", {}).values():
        lines.append(f"workers {row['workers']}: {row['episodes']} episodes of at most {row['time_limit_s']:g} s "
                     f"simulated in {row['wall_s']:.1f} s wall -> {row['episodes_per_minute']:.2f} episodes/minute")
    return lines
