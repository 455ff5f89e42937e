"""The `tooluse` command line."""

import argparse
import json
import sys
import time
from pathlib import Path

BENCH_PARTS = ("station", "perception", "abstract", "episode")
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


def non_negative_int(flag: str):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{flag} must be an integer, got {text!r}") from None
        if value < 0:
            raise argparse.ArgumentTypeError(f"{flag} must not be negative, got {text!r}")
        return value
    return parse


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="tooluse",
        description="A simulated Baxter learns to use a hook tool to pull a cube out of a narrow tube "
                    "(Wicaksono & Sammut, 'Tool Use Learning for a Real Robot'), in one Drake diagram.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    simulate = commands.add_parser(
        "simulate", help="run one tool-use episode of the full diagram (or, with --hold, the bare station)",
        description="Run one episode of the whole diagram: perception, translator, Prolog planner and controllers "
                    "drive Baxter to pull the cube out of the tube with one tool. Prints the outcome (judged from "
                    "the plant: has the cube left the tube?) and the actions with their timings, and writes "
                    "outcome.json into --out. With --hold, only the station runs, the arms holding their posture.")
    simulate.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE",
                          help="scenario YAML file (default: models/scenarios/default.yaml)")
    simulate.add_argument("--tool", metavar="ID",
                          help="the tool to use: a tool name of the scenario (e.g. tool_b) or a perception id "
                               "(tool_1, ...); default: the scenario's teacher_tool")
    simulate.add_argument("--duration", type=positive_float("--duration"), default=None, metavar="T",
                          help="time limit of the episode in simulated seconds (default 90); with --hold, how "
                               "long to simulate (default 2)")
    simulate.add_argument("--hold", action="store_true", help="simulate the station alone, arms holding posture")
    simulate.add_argument("--out", default="runs/simulate", metavar="DIR",
                          help="where outcome.json goes (default: runs/simulate)")
    simulate.add_argument("--meshcat", action="store_true",
                          help="start Drake's Meshcat on localhost, print its URL and show the simulation live")
    simulate.add_argument("--record", metavar="HTML", help="write Meshcat's self-contained HTML replay to this file")
    simulate.add_argument("--snapshot", metavar="DIR",
                          help="write both cameras' images (PNG), plain and with the detected objects marked, "
                               "at the end into DIR")

    learn = commands.add_parser(
        "learn", help="learn the tool_pose hypothesis by trial and error (Algorithm 2)",
        description="The teacher demonstrates with the scenario's teacher_tool; then Baxter learns the tool_pose "
                    "hypothesis by trial and error, every trial a full simulated episode judged by physics, until "
                    "K consecutive successes or N trials. Prints a line per trial; writes DIR/result.json (every "
                    "trial, h_s and h_g after it, the summary), DIR/hypothesis.pl and DIR/learning_curve.png. Run "
                    "again with the same DIR, it resumes after the last finished trial.")
    learn.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    learn.add_argument("--seed", type=non_negative_int("--seed"), default=0, metavar="N",
                       help="seed of the cube's positions (default 0)")
    learn.add_argument("--out", required=True, metavar="DIR", help="output folder (new, empty, or this run's)")
    learn.add_argument("--record", action="store_true", help="also write each trial's Meshcat HTML replay into DIR")
    learn.add_argument("--successes", type=non_negative_int("--successes"), default=3, metavar="K",
                       help="consecutive successes that end learning (default 3)")
    learn.add_argument("--trials", type=non_negative_int("--trials"), default=20, metavar="N",
                       help="the most trials (default 20)")

    evaluate = commands.add_parser(
        "evaluate", help="run a learned hypothesis on fresh configurations and report its success rate",
        description="Run the hypothesis of a learning run (DIR/hypothesis.pl) on M fresh configurations: the cube, "
                    "the tube and the tools placed at random (seeded); each episode selects its tool by the "
                    "learned version space. Prints each episode and the success rate.")
    evaluate.add_argument("--hypothesis", required=True, metavar="FILE", help="a hypothesis.pl written by learn")
    evaluate.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    evaluate.add_argument("--episodes", type=non_negative_int("--episodes"), default=10, metavar="M",
                          help="how many configurations (default 10)")
    evaluate.add_argument("--seed", type=non_negative_int("--seed"), default=0, metavar="N",
                          help="seed of the configurations")
    evaluate.add_argument("--out", metavar="JSON", help="also write the results to this JSON file")

    bench = commands.add_parser(
        "bench", help="measure speed: simulation, perception, abstract layer, one teacher episode",
        description="Measure speed (figures are reported, never asserted): the real-time factor of the station "
                    "simulated for --duration seconds with both cameras rendered at their scenario rates and "
                    "without cameras; milliseconds per frame of detection alone and of rendering plus detection, "
                    "per camera; microseconds per translator update, plan and primitive goal; and the wall time "
                    "and real-time factor of one teacher episode in a process of its own, of the plant alone "
                    "replaying the episode's station inputs (same scene, same plant steps), their ratio, and the "
                    "episode process's peak resident memory. Prints a table and, with --out, writes JSON.")
    bench.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    bench.add_argument("--duration", type=positive_float("--duration"), default=10.0, metavar="T",
                       help="simulated seconds per measurement (default: 10)")
    bench.add_argument("--out", metavar="JSON", help="also write the figures to this JSON file")
    bench.add_argument("--only", nargs="+", choices=BENCH_PARTS, metavar="PART",
                       help=f"measure only these parts ({', '.join(BENCH_PARTS)})")
    return parser


def start_meshcat(live: bool):
    from pydrake.geometry import Meshcat, MeshcatParams

    # Drake's default host is every interface; the viewer is for this machine only.
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    if live:
        print(f"Meshcat is listening at {meshcat.web_url()}", flush=True)
    return meshcat


def command_simulate(args) -> int:
    from diagrams.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    record = Path(args.record) if args.record else None
    snapshot = Path(args.snapshot) if args.snapshot else None
    check_writable("--record", record.parent if record else None)
    check_writable("--snapshot", snapshot)
    if not args.hold:
        check_writable("--out", Path(args.out))
    meshcat = start_meshcat(args.meshcat) if (args.meshcat or record) else None
    if args.hold:
        diagram, station, context = simulate_holding_posture(scenario, args.duration or 2.0, meshcat, args.meshcat)
    else:
        diagram, station, context = run_one_episode(scenario, args, meshcat)
    if record:
        record.write_text(meshcat.StaticHtml())
        print(f"wrote {record}")
    if snapshot:
        from diagrams.snapshot import write_snapshots

        for path in write_snapshots(station, station.GetMyContextFromRoot(context), snapshot, scenario=scenario):
            print(f"wrote {path}")
    if args.meshcat and sys.stdin.isatty():
        input("Meshcat stays up; press Enter to quit. ")
    return 0


def simulate_holding_posture(scenario, duration: float, meshcat, live: bool):
    from pydrake.systems.analysis import Simulator

    from diagrams.station import MakeStation, hold_posture

    station = MakeStation(scenario, meshcat)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    hold_posture(station, context, scenario)
    if live:
        simulator.set_target_realtime_rate(1.0)
    if meshcat is not None:
        meshcat.StartRecording()
    start = time.perf_counter()
    simulator.AdvanceTo(duration)
    wall = time.perf_counter() - start
    if meshcat is not None:
        meshcat.StopRecording()
        meshcat.PublishRecording()
    print(f"simulated {duration:g} s in {wall:.2f} s wall time (real-time factor {duration / wall:.2f})")
    return station, station, context


def run_one_episode(scenario, args, meshcat):
    from diagrams.tool_use import EpisodeRun, resolve_tool

    tool = resolve_tool(scenario, args.tool)
    run = EpisodeRun(scenario, tool=tool, meshcat=meshcat, live=args.meshcat)
    outcome = run.run(time_limit=args.duration or 90.0)
    print(f"tool {tool}: {outcome.result} ({outcome.reason})")
    for action in outcome.actions:
        print(f"  {action.start:7.2f} s - {action.end:7.2f} s  {action.name}({', '.join(action.args)})")
    print(f"simulated {outcome.simulated_s:.2f} s in {outcome.wall_s:.2f} s wall time "
          f"(real-time factor {outcome.simulated_s / outcome.wall_s:.2f})")
    path = Path(args.out) / "outcome.json"
    outcome.write(path)
    print(f"wrote {path}")
    return run.diagram, run.diagram.GetSubsystemByName("station"), run.context


def check_writable(flag: str, directory: Path | None) -> None:
    if directory is None:
        return
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"{flag}: {str(directory)!r} is not a directory")
    directory.mkdir(parents=True, exist_ok=True)


def command_learn(args) -> int:
    from diagrams.learning import LearningRun, LearningSettings
    from diagrams.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out: {str(out)!r} is not a directory")
    settings = LearningSettings(consecutive_successes=args.successes, max_trials=args.trials)
    start = time.perf_counter()
    result = LearningRun(scenario, Path(args.scenario), args.seed, out, settings, record=args.record).run()
    summary = result["summary"]
    state = (f"converged after {summary['trials_to_convergence']} trials" if summary["converged"]
             else f"did not converge in {summary['trials']} trials" + (f" ({summary['stopped']})"
                                                                      if summary["stopped"] else ""))
    print(f"{state}; h_s {summary['initial_hs_size']} -> {summary['final_hs_size']} literals, "
          f"h_g {summary['final_hg_size']} literals; {time.perf_counter() - start:.0f} s wall")
    print(f"final h_g: {summary['final_hg']}")
    print(f"wrote {out / 'result.json'}, {out / 'hypothesis.pl'}, {out / 'learning_curve.png'}")
    return 0


def command_evaluate(args) -> int:
    from diagrams.learning import evaluate
    from diagrams.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    report = evaluate(Path(args.hypothesis), scenario, args.episodes, args.seed)
    print(f"success rate {report['successes']}/{args.episodes} ({100 * report['success_rate']:.0f} %)")
    if args.out:
        Path(args.out).write_text(json.dumps(report, indent=1) + "\n")
        print(f"wrote {args.out}")
    return 0


def command_bench(args) -> int:
    from diagrams.bench import report_lines, run_benchmarks
    from diagrams.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    parts = args.only or list(BENCH_PARTS)
    figures = {"scenario": str(args.scenario), **run_benchmarks(scenario, args.duration, parts)}
    for line in report_lines(figures):
        print(line)
    if args.out:
        Path(args.out).write_text(json.dumps(figures, indent=2) + "\n")
        print(f"wrote {args.out}")
    return 0


COMMANDS = {"simulate": command_simulate, "learn": command_learn, "evaluate": command_evaluate,
            "bench": command_bench}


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
