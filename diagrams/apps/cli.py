"""The `tooluse` command line."""

import argparse
import json
import sys
import time
from pathlib import Path

from diagrams.apps.progress import Progress

BENCH_PARTS = ("station", "perception", "abstract", "episode", "workers")
DEFAULT_SCENARIO = "package://tooluse/scenarios/default.yaml"  # models/scenarios/default.yaml, installed with tooluse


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


def positive_int(flag: str):
    def parse(text: str) -> int:
        value = non_negative_int(flag)(text)
        if value == 0:
            raise argparse.ArgumentTypeError(f"{flag} must be at least 1, got {text!r}")
        return value
    return parse


def seed_range(text: str) -> list[int]:
    """A-B (both included) or a single seed N."""
    first, dash, last = text.partition("-")
    try:
        seeds = list(range(int(first), int(last if dash else first) + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seeds must be A-B (for example 0-19) or N, got {text!r}") from None
    if int(first) < 0 or not seeds:
        raise argparse.ArgumentTypeError(f"--seeds must be A-B with 0 <= A <= B, got {text!r}")
    return seeds


def host_port(text: str) -> str:
    host, colon, port = text.rpartition(":")
    if not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(f"--address must be HOST:PORT (a Ray head's address), got {text!r}")
    return text


def add_worker_flags(parser, runs: str) -> None:
    parser.add_argument("--workers", type=positive_int("--workers"), default=None, metavar="N",
                        help=f"run {runs} on N worker processes with Ray (default 1: one after the other in this "
                             f"process, without Ray; with --address, default: every CPU of the cluster)")
    parser.add_argument("--address", type=host_port, default=None, metavar="HOST:PORT",
                        help="join the Ray cluster whose head listens at HOST:PORT (`ray start --head`) instead of "
                             "starting Ray on this machine")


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
                          help=f"scenario YAML file (default: {DEFAULT_SCENARIO}, the paper's experiment)")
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
                    "trial, h_s and h_g after it, the summary), DIR/hypothesis.pl, DIR/learning_curve.png, each "
                    "trial's first look DIR/trial_NN_selection.png and the page DIR/report.html. Run again with the "
                    "same DIR, it resumes after the last finished trial. With --seeds A-B, one learning run per "
                    "seed, each in DIR/seed-NN/, on --workers processes; then DIR/summary.json (per seed: trials to "
                    "convergence, final h_s and h_g, wall time; their distribution), DIR/trials_histogram.png and "
                    "the page DIR/report.html.")
    learn.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    seeds = learn.add_mutually_exclusive_group()
    seeds.add_argument("--seed", type=non_negative_int("--seed"), default=0, metavar="N",
                       help="seed of the cube's positions (default 0)")
    seeds.add_argument("--seeds", type=seed_range, default=None, metavar="A-B",
                       help="learn every seed from A to B, one whole learning run per seed")
    learn.add_argument("--out", required=True, metavar="DIR", help="output folder (new, empty, or this run's)")
    learn.add_argument("--record", action="store_true", help="also write each trial's Meshcat HTML replay into DIR")
    learn.add_argument("--successes", type=non_negative_int("--successes"), default=3, metavar="K",
                       help="consecutive successes that end learning (default 3)")
    learn.add_argument("--trials", type=non_negative_int("--trials"), default=20, metavar="N",
                       help="the most trials (default 20)")
    add_worker_flags(learn, "the seeds' learning runs")

    evaluate = commands.add_parser(
        "evaluate", help="run a learned hypothesis on fresh configurations and report its success rate",
        description="Run the hypothesis of a learning run (DIR/hypothesis.pl), or each seed's of a multi-seed "
                    "learning folder, on M fresh layouts: the cube, the tube and the tools placed at random (seeded), "
                    "the same layouts for every model. Before anything runs, a layout whose tools' geometry allows no "
                    "way to take the cube out is no_tool, one whose ways the arm cannot carry out unreachable. Each "
                    "episode selects its tool, grasp and hook by the learned version space among those the robot's "
                    "own IK can carry out, or refuses. Prints each episode (the tool, its shape, grasp and hook, the "
                    "cube, the outcome and why); then the success rate over all episodes with its Wilson 95 % "
                    "interval, failures (the model was wrong) apart from refusals and errors; each refusal and "
                    "failure is checked by trying the layout's other ways, and one that works makes it a failure; "
                    "the excluded categories with their counts and reasons, and the success rate over the episodes "
                    "not proved impossible (per model, and pooled over several). Writes DIR/evaluation.json and the "
                    "page DIR/report.html. Episode k's layout comes from seed * 1000 + k, so the results are the same "
                    "for any --workers.")
    evaluate.add_argument("--hypothesis", required=True, metavar="PATH",
                          help="a hypothesis.pl written by learn, or a folder of learn --seeds (each seed's)")
    evaluate.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    evaluate.add_argument("--episodes", type=non_negative_int("--episodes"), default=10, metavar="M",
                          help="how many configurations (default 10)")
    evaluate.add_argument("--seed", type=non_negative_int("--seed"), default=0, metavar="N",
                          help="seed of the configurations")
    evaluate.add_argument("--duration", type=positive_float("--duration"), default=60.0, metavar="T",
                          help="time limit of each episode in simulated seconds (default 60)")
    evaluate.add_argument("--out", metavar="DIR",
                          help="output folder of evaluation.json (no paths, no wall times: the same for the same "
                               "hypothesis, scenario and seed) and report.html (default: evaluation-seedN beside "
                               "the hypothesis file)")
    add_worker_flags(evaluate, "the episodes")

    report = commands.add_parser(
        "report", help="rebuild the report page DIR/report.html of a run",
        description="Rebuild DIR/report.html, one self-contained page, from what DIR holds: a learning run's "
                    "result.json (a row per trial, the learning curve, the final hypothesis, links to the replays), "
                    "an evaluation's evaluation.json, or a multi-seed run's summary.json (and each seed's page).")
    report.add_argument("dir", metavar="DIR", help="the folder of a learning run, an evaluation or a multi-seed run")

    bench = commands.add_parser(
        "bench", help="measure speed: simulation, perception, abstract layer, one teacher episode",
        description="Measure speed (figures are reported, never asserted): the real-time factor of the station "
                    "simulated for --duration seconds with both cameras rendered at their scenario rates and "
                    "without cameras; milliseconds per frame of detection alone and of rendering plus detection, "
                    "per camera; microseconds per translator update, plan and primitive goal; the wall time "
                    "and real-time factor of one teacher episode in a process of its own, of the plant alone replaying "
                    "its station inputs (same scene, same plant steps), their ratio, and the episode process's peak "
                    "resident memory; and episodes per minute of a short batch of "
                    "episodes (the teacher's tool on random layouts, at most --duration simulated seconds each) "
                    "in this process and on 2 Ray workers. Prints a table and, with --out, writes JSON.")
    bench.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="FILE", help="scenario YAML file")
    bench.add_argument("--duration", type=positive_float("--duration"), default=10.0, metavar="T",
                       help="simulated seconds per measurement (default: 10)")
    bench.add_argument("--out", metavar="JSON", help="also write the figures to this JSON file")
    bench.add_argument("--only", nargs="+", choices=BENCH_PARTS, metavar="PART",
                       help=f"measure only these parts ({', '.join(BENCH_PARTS)})")

    design = commands.add_parser(
        "design", help="design, print and test the tool the learned hypothesis asks for when none is at hand",
        description="Look at the scenario's table and select a tool by the learned version space (DIR/hypothesis.pl). "
                    "When a tool there satisfies h_g, say which and design nothing (exit status 3). Otherwise design "
                    "the least-material tool that satisfies the learned clause in the tube and with the cube as "
                    "perception measured them (prolog/design.pl), write it out as tool.yaml (tool-set format), "
                    "tool.stl (millimetres) and design.png, place it on the table where the right arm can take it "
                    "and run one episode with it, physics judging: outcome.json and design.json, with --record "
                    "replay.html. Exit status 0 when the printed tool took the cube out, 1 when it did not, 2 for "
                    "an error (bad flags or files, or constraints that cannot hold together, named).")
    design.add_argument("--hypothesis", required=True, metavar="FILE", help="a hypothesis.pl written by learn")
    design.add_argument("--scenario", required=True, metavar="FILE", help="scenario YAML file")
    design.add_argument("--out", required=True, metavar="DIR", help="output folder")
    design.add_argument("--record", action="store_true", help="also write the test episode's Meshcat replay")
    design.add_argument("--duration", type=positive_float("--duration"), default=60.0, metavar="T",
                        help="time limit of the test episode in simulated seconds (default 60)")
    return parser


def start_meshcat(live: bool):
    from pydrake.geometry import Meshcat, MeshcatParams

    # Drake's default host is every interface; the viewer is for this machine only.
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    if live:
        print(f"Meshcat is listening at {meshcat.web_url()}", flush=True)
    return meshcat


def command_simulate(args) -> int:
    from diagrams.scenario_loading import LoadScenario

    scenario = LoadScenario(args.scenario)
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
        from diagrams.apps.snapshot import write_snapshots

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
    from diagrams.experiments.episode import EpisodeRun
    from diagrams.experiments.teacher import tool_chooser

    run = EpisodeRun(scenario, choose=tool_chooser(scenario, args.tool), meshcat=meshcat, live=args.meshcat)
    outcome = run.run(time_limit=args.duration or 90.0)
    print(f"tool {outcome.tool}: {outcome.result} ({outcome.reason})")
    for action in outcome.actions:
        print(f"  {action.start:7.2f} s - {action.end:7.2f} s  {action.name}({', '.join(action.args)})")
    print(f"simulated {outcome.simulated_s:.2f} s in {outcome.wall_s:.2f} s wall time "
          f"(real-time factor {outcome.simulated_s / outcome.wall_s:.2f})")
    path = Path(args.out) / "outcome.json"
    outcome.write(path)
    print(f"wrote {path}")
    return run.diagram, run.diagram.GetSubsystemByName("station"), run.context


def check_writable(flag: str, directory: Path | None) -> None:
    """The folder exists or can be made, before anything runs."""
    if directory is None:
        return
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"{flag}: {str(directory)!r} is not a directory")
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(f"{flag}: cannot make the folder {str(directory)!r}: {error.strerror}") from None


def scenario_path(text: str) -> Path:
    """The scenario file a --scenario names: a path, or package://tooluse/scenarios/..."""
    from diagrams.scenario_loading import resolve_path

    return resolve_path(text, Path())


def check_workers_flags(args) -> None:
    if args.seeds is None and (args.workers is not None or args.address is not None):
        raise UsageError("--workers and --address run several seeds' learning runs: give --seeds A-B")


def trials_done(out: Path) -> int:
    """How many trials (repeats not counted) the run in `out` has finished, from its result.json."""
    try:
        return json.loads((out / "result.json").read_text()).get("summary", {}).get("trials", 0)
    except (OSError, json.JSONDecodeError):
        return 0


def command_learn(args) -> int:
    from diagrams.experiments.learning import LearningRun, LearningSettings
    from diagrams.scenario_loading import LoadScenario

    check_workers_flags(args)
    path = scenario_path(args.scenario)
    scenario = LoadScenario(path)
    out = Path(args.out)
    check_writable("--out", out)
    settings = LearningSettings(consecutive_successes=args.successes, max_trials=args.trials)
    if args.seeds is not None:
        return learn_seeds(args, path, out, settings)
    start = time.perf_counter()
    with Progress(settings.max_trials, "trial", "trials (at most)") as bar:
        def progress(line: str) -> None:
            bar.line(line)
            if bar.bar is not None:
                bar.reach(trials_done(out))

        result = LearningRun(scenario, path, args.seed, out, settings, record=args.record, progress=progress).run()
    summary = result.summary
    if summary.converged:
        state = f"converged after {summary.trials_to_convergence} trials"
    elif summary.not_carried_out:
        state = (f"did not converge in {summary.trials} trials: converged except for what could not be carried out "
                 f"({'; '.join(summary.not_carried_out)})")
    else:
        state = f"did not converge in {summary.trials} trials" + (f" ({summary.stopped})" if summary.stopped else "")
    clauses = len(summary.final.g)
    print(f"{state}; h_s {summary.initial_hs_size} -> {summary.final.hs_size} literals, "
          f"h_g {summary.final.hg_size} literals{f' ({clauses} clauses left apart)' if clauses > 1 else ''}; "
          f"{time.perf_counter() - start:.0f} s wall")
    print(f"final h_g: {summary.final.hg}")
    print(f"wrote {out / 'result.json'}, {out / 'hypothesis.pl'}, {out / 'learning_curve.png'}")
    return write_report_of(out)


def write_report_of(directory: Path) -> int:
    from diagrams.apps.report import write_report

    for page in write_report(directory):
        print(f"wrote {page}")
    return 0


def learn_seeds(args, path: Path, out: Path, settings) -> int:
    from diagrams.experiments.parallel import Workers
    from diagrams.experiments.seeds import learn_seeds

    start = time.perf_counter()
    with Workers(args.workers, args.address) as workers, Progress(len(args.seeds), "seed", "seeds") as bar:
        summary = learn_seeds(path, args.seeds, out, settings, workers, progress=bar.line,
                              seed_done=lambda seed: bar.advance(), record=args.record)
    for run in summary["seeds"]:
        if run["final_hs"] is None:
            print(f"seed {run['seed']:2d}: cannot learn: {run['stopped']}")
            continue
        state = (f"converged after {run['trials_to_convergence']} trials" if run["converged"]
                 else f"converged except for what could not be carried out, after {run['trials']} trials"
                 if run["converged_except"] else f"did not converge in {run['trials']} trials")
        print(f"seed {run['seed']:2d}: {state}; |h_s| {run['final_hs_size']}, |h_g| {run['final_hg_size']}; "
              f"{run['wall_s']:.0f} s wall")
    d = summary["trials_to_convergence"]
    if d["converged"]:
        print(f"trials to convergence over the {d['converged']} of {d['seeds']} seeds that converged: median "
              f"{d['median']:g}, quartiles {d['q1']:g}-{d['q3']:g}, min {d['min']}, max {d['max']}")
    else:
        print(f"none of the {d['seeds']} seeds converged")
    print(f"{len(args.seeds)} seeds in {time.perf_counter() - start:.0f} s wall; wrote {out / 'summary.json'}, "
          f"{out / 'trials_histogram.png'} and a folder per seed")
    return write_report_of(out)


def command_evaluate(args) -> int:
    from diagrams.experiments.evaluation import evaluate
    from diagrams.experiments.parallel import Workers

    path = scenario_path(args.scenario)
    hypothesis = Path(args.hypothesis)
    out = Path(args.out) if args.out else (hypothesis if hypothesis.is_dir() else hypothesis.parent) / \
        f"evaluation-seed{args.seed}"
    check_writable("--out", out)
    start = time.perf_counter()
    with Workers(args.workers, args.address) as workers, Progress(args.episodes, "episode", "episodes") as bar:
        def progress(line: str) -> None:
            bar.line(line)
            bar.advance()

        report = evaluate(hypothesis, path, args.episodes, args.seed, workers, progress=progress,
                          time_limit=args.duration, looks=out)
        count = workers.limit if workers.uses_ray else 1
    wall = time.perf_counter() - start
    for label, summary in ([(m["hypothesis"], m) for m in report["models"]] + [("pooled", report["pooled"])]
                           if "models" in report else [("", report)]):
        for line in summary_lines(summary):
            print(f"{label}: {line}" if label else line)
    print(f"{args.episodes} episodes in {wall:.0f} s wall on {count} worker{'s' if count > 1 else ''}")
    (out / "evaluation.json").write_text(json.dumps(report, indent=1) + "\n")
    print(f"wrote {out / 'evaluation.json'}")
    return write_report_of(out)


def percent(rate: float) -> str:
    return f"{100 * rate:.0f} %"


def summary_lines(summary: dict) -> list[str]:
    """What an evaluation's summary (evaluation.summarize) says, in words: the rate over all episodes first."""
    counts, runs = summary["counts"], summary["episodes_run"]
    low, high = summary["success_rate_wilson95"]
    low_p, high_p = summary["success_rate_possible_wilson95"]
    lines = [f"success rate over all {runs} episodes: {counts['success']}/{runs} ({percent(summary['success_rate'])}, "
             f"Wilson 95 % interval {percent(low)}-{percent(high)}); {counts['failure']} failures (the model was "
             f"wrong: the plan ran and the cube stayed, or it refused where another way takes the cube out), "
             f"{counts['refused']} refusals (no tool satisfied h_g, and no other way took the cube out either), "
             f"{counts['error']} errors (execution went wrong)"]
    lines += [f"excluded, {e['category']}: {e['count']} ({e['reason']})" for e in summary["excluded"]]
    lines.append(f"success rate over the {summary['possible']} episodes not proved impossible: {counts['success']}/"
                 f"{summary['possible']} ({percent(summary['success_rate_possible'])}, Wilson 95 % interval "
                 f"{percent(low_p)}-{percent(high_p)})")
    return lines


def command_report(args) -> int:
    return write_report_of(Path(args.dir))


def command_bench(args) -> int:
    from diagrams.apps.bench import report_lines, run_benchmarks
    from diagrams.scenario_loading import LoadScenario

    path = scenario_path(args.scenario)
    scenario = LoadScenario(path)
    parts = args.only or list(BENCH_PARTS)
    with Progress(len(parts), "part", "bench") as bar:
        figures = {"scenario": path.name, **run_benchmarks(scenario, args.duration, parts,
                                                             done=lambda part: bar.advance())}
    for line in report_lines(figures):
        print(line)
    if args.out:
        Path(args.out).write_text(json.dumps(figures, indent=2) + "\n")
        print(f"wrote {args.out}")
    return 0


def command_design(args) -> int:
    from diagrams.experiments.design import DesignRun, scene_text

    check_writable("--out", Path(args.out))
    report = DesignRun(Path(args.hypothesis), Path(args.scenario), Path(args.out), args.record, args.duration).run()
    print(f"perceived: {scene_text(report.scene)}")
    if report.status == "not_needed":
        print(f"nothing to design: {report.satisfying} on the table satisfies h_g")
        return 3
    tool, outcome = report.tool, report.outcome
    print(f"designed: handle {1000 * tool.handle_length:.1f} x {1000 * tool.handle_width:.1f} mm, hook on the "
          f"{tool.hook_side} at the back {1000 * tool.hook_length:.1f} x {1000 * tool.hook_width:.1f} mm, "
          f"{1000 * tool.thickness:.0f} mm thick ({tool.minimality}); assumed: {', '.join(tool.assumptions) or 'none'}")
    print(f"printed at ({report.place[0]:.2f}, {report.place[1]:.2f}); episode: {outcome.result} ({outcome.reason})")
    for path in report.files:
        print(f"wrote {path}")
    write_report_of(Path(args.out))
    return 0 if outcome.result == "success" else 1


COMMANDS = {"simulate": command_simulate, "learn": command_learn, "evaluate": command_evaluate,
            "report": command_report, "bench": command_bench, "design": command_design}


def main(argv=None) -> int:
    from diagrams.apps.report import ReportError
    from diagrams.experiments.parallel import WorkersError
    from diagrams.scenario import ScenarioError

    args = build_parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except (ScenarioError, UsageError, ReportError, WorkersError) as error:
        print(f"tooluse {args.command}: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
