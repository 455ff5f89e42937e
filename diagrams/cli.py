"""The `tooluse` command line."""

import argparse
import json
import sys
import time
from pathlib import Path

DEFAULT_SCENARIO = str(Path(__file__).resolve().parent.parent / "models" / "scenarios" / "default.yaml")


class UsageError(Exception):
    """A command-line value that cannot be used; the message names the flag and the value."""


def positive_float(flag: str):
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{flag} must be a number, got {text!r}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"{flag} must be positive, got {text!r}")
        return value
    return parse


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="tooluse",
        description="A simulated Baxter learns to use a hook tool to pull a cube out of a narrow tube "
                    "(Wicaksono & Sammut, 'Tool Use Learning for a Real Robot'), in one Drake diagram.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    simulate = commands.add_parser(
        "simulate", help="run the station with the arms holding their posture",
        description="Simulate the Baxter station of a scenario for a while, the arms holding their posture. "
                    "Optionally show it in Meshcat, record a self-contained HTML replay, and write the cameras' "
                    "images as PNG.")
    simulate.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE",
                          help="scenario YAML file (default: models/scenarios/default.yaml)")
    simulate.add_argument("--duration", type=positive_float("--duration"), default=2.0, metavar="T",
                          help="simulated seconds (default: 2)")
    simulate.add_argument("--meshcat", action="store_true",
                          help="start Drake's Meshcat on localhost, print its URL and show the simulation live")
    simulate.add_argument("--record", metavar="HTML", help="write Meshcat's self-contained HTML replay to this file")
    simulate.add_argument("--snapshot", metavar="DIR", help="write both cameras' images (PNG) at the end into DIR")

    bench = commands.add_parser(
        "bench", help="measure speed: real-time factor with and without cameras",
        description="Measure the real-time factor of simulating the station for --duration seconds with both "
                    "cameras rendered at their scenario rates, and without cameras. Prints a table and, with "
                    "--out, writes the figures as JSON.")
    bench.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    bench.add_argument("--duration", type=positive_float("--duration"), default=10.0, metavar="T",
                       help="simulated seconds per measurement (default: 10)")
    bench.add_argument("--out", metavar="JSON", help="also write the figures to this JSON file")
    return parser


def start_meshcat(live: bool):
    from pydrake.geometry import Meshcat, MeshcatParams

    # Drake's default host is every interface; the viewer is for this machine only.
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    if live:
        print(f"Meshcat is listening at {meshcat.web_url()}", flush=True)
    return meshcat


def command_simulate(args) -> int:
    import numpy as np
    from pydrake.systems.analysis import Simulator

    from diagrams.scenario import load_scenario
    from diagrams.snapshot import write_snapshots
    from diagrams.station import MakeStation

    scenario = load_scenario(args.scenario)
    record = Path(args.record) if args.record else None
    snapshot = Path(args.snapshot) if args.snapshot else None
    check_writable("--record", record.parent if record else None)
    check_writable("--snapshot", snapshot)
    meshcat = start_meshcat(args.meshcat) if (args.meshcat or record) else None
    station = MakeStation(scenario, meshcat)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    station.GetInputPort("right_arm.desired_state").FixValue(
        context, np.concatenate([scenario.right_arm_posture, np.zeros(7)]))
    station.GetInputPort("gripper.position_command").FixValue(context, [scenario.gripper_opening])
    if args.meshcat:
        simulator.set_target_realtime_rate(1.0)
    if meshcat is not None:
        meshcat.StartRecording()
    start = time.perf_counter()
    simulator.AdvanceTo(args.duration)
    wall = time.perf_counter() - start
    print(f"simulated {args.duration:g} s in {wall:.2f} s wall time (real-time factor {args.duration / wall:.2f})")
    if meshcat is not None:
        meshcat.StopRecording()
        meshcat.PublishRecording()
    if record:
        record.write_text(meshcat.StaticHtml())
        print(f"wrote {record}")
    if snapshot:
        for path in write_snapshots(station, context, snapshot):
            print(f"wrote {path}")
    if args.meshcat and sys.stdin.isatty():
        input("Meshcat stays up; press Enter to quit. ")
    return 0


def check_writable(flag: str, directory: Path | None) -> None:
    if directory is None:
        return
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"{flag}: {str(directory)!r} is not a directory")
    directory.mkdir(parents=True, exist_ok=True)


def command_bench(args) -> int:
    from diagrams.bench import bench_station
    from diagrams.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    figures = {"scenario": str(args.scenario), "station": bench_station(scenario, args.duration)}
    for name, row in figures["station"].items():
        print(f"station {name:<14} {row['simulated_s']:6.1f} s simulated in {row['wall_s']:7.2f} s wall "
              f"-> real-time factor {row['real_time_factor']:.3f}")
    if args.out:
        Path(args.out).write_text(json.dumps(figures, indent=2) + "\n")
        print(f"wrote {args.out}")
    return 0


COMMANDS = {"simulate": command_simulate, "bench": command_bench}


def main(argv=None) -> int:
    from diagrams.scenario import ScenarioError

    args = build_parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except (ScenarioError, UsageError) as error:
        print(f"tooluse {args.command}: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
