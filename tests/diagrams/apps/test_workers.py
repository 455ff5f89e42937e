"""`tooluse evaluate` on Ray workers: two workers give the report of one; a worker killed in the
middle of an episode has that episode run again, and the totals are right; a Ray head started here on 127.0.0.1
is joined with --address. Each evaluation is two episodes of at most 2 simulated seconds on the short scenario."""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from diagrams.scenario import MODELS_DIR

from support.hypotheses import SHORT_HYPOTHESIS
from support.processes import alive, command_line, descendants

SHORT = MODELS_DIR / "scenarios" / "short.yaml"
RAY = Path(sys.executable).with_name("ray")
EPISODE_TASK = "ray::evaluation_episode"


def evaluate_command(out: Path, *extra: str) -> list[str]:
    """An evaluation that writes its report into the folder `out` (evaluation.json, report.html)."""
    return [sys.executable, "-m", "diagrams.apps.cli", "evaluate", "--hypothesis", str(SHORT_HYPOTHESIS),
            "--scenario", str(SHORT), "--episodes", "2", "--seed", "0", "--duration", "2", "--out", str(out), *extra]


def run(command: list[str], env=None) -> subprocess.CompletedProcess:
    result = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
    assert result.returncode == 0, result.stderr
    return result


def episode_lines(stdout: str) -> list[str]:
    return sorted(line for line in stdout.splitlines() if line.startswith("episode "))


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The report and the episode lines of one worker, in this process's own way: no Ray."""
    out = tmp_path_factory.mktemp("serial")
    result = run(evaluate_command(out))
    report = json.loads((out / "evaluation.json").read_text())
    assert [row["episode"] for row in report["episodes"]] == [0, 1]
    return (out / "evaluation.json").read_bytes(), episode_lines(result.stdout)


def test_two_workers_give_the_same_report(serial, tmp_path):
    out = tmp_path / "evaluation"
    result = run(evaluate_command(out, "--workers", "2"))
    assert (out / "evaluation.json").read_bytes() == serial[0]
    assert episode_lines(result.stdout) == serial[1]
    assert "on 2 workers" in result.stdout


def test_a_worker_killed_during_an_episode_has_it_run_again(serial, tmp_path):
    out = tmp_path / "evaluation"
    driver = subprocess.Popen(evaluate_command(out, "--workers", "2"), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    killed = None
    deadline = time.monotonic() + 300
    while killed is None and driver.poll() is None and time.monotonic() < deadline:
        running = [pid for pid in descendants(driver.pid) if command_line(pid).startswith(EPISODE_TASK)]
        if running:
            time.sleep(0.3)  # well inside the episode, which takes about a second
            if command_line(running[0]).startswith(EPISODE_TASK):
                os.kill(running[0], signal.SIGKILL)
                killed = running[0]
        time.sleep(0.2)
    stdout, stderr = driver.communicate(timeout=600)
    assert killed is not None, "no worker was seen running an episode"
    assert driver.returncode == 0, stderr
    # Rerun, not lost and not counted twice: the report and its lines are those of an undisturbed run.
    assert (out / "evaluation.json").read_bytes() == serial[0]
    assert episode_lines(stdout) == serial[1]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def ray_head():
    """A Ray head on 127.0.0.1 with 2 CPUs, started here with its own home (its own auth token) and temporary
    folder; ended by signalling the `ray start --block` process, and anything left of it by its ids."""
    work = Path(tempfile.mkdtemp(prefix="rayhead", dir="/tmp"))  # short: Ray's socket paths must stay short
    env = dict(os.environ, HOME=str(work), RAY_USAGE_STATS_ENABLED="0")
    subprocess.run([str(RAY), "get-auth-token", "--generate"], env=env, capture_output=True, check=True)
    port = free_port()
    head = subprocess.Popen([str(RAY), "start", "--head", "--node-ip-address=127.0.0.1", f"--port={port}",
                             "--num-cpus=2", "--include-dashboard=false", "--disable-usage-stats",
                             f"--temp-dir={work / 'r'}", "--block"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                assert head.poll() is None and time.monotonic() < deadline, "the Ray head did not start"
                time.sleep(0.5)
        yield f"127.0.0.1:{port}", env
    finally:
        started = descendants(head.pid)
        head.send_signal(signal.SIGTERM)
        try:
            head.wait(timeout=60)
        except subprocess.TimeoutExpired:
            head.kill()
        for pid in started:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
        shutil.rmtree(work, ignore_errors=True)


def test_a_ray_head_on_loopback_is_joined_with_address(serial, ray_head, tmp_path):
    address, env = ray_head
    out = tmp_path / "evaluation"
    result = run(evaluate_command(out, "--address", address), env=env)
    assert (out / "evaluation.json").read_bytes() == serial[0]
    assert "on 2 workers" in result.stdout  # every CPU of the cluster


def test_an_address_where_no_cluster_listens_is_a_clear_error(tmp_path):
    result = subprocess.run(evaluate_command(tmp_path / "evaluation", "--address", f"127.0.0.1:{free_port()}"),
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    assert "no Ray cluster answers there" in result.stderr and "Traceback" not in result.stderr
