"""Episodes per minute with one worker and with two: the same short batch of episodes run in this process and on
two local Ray workers (diagrams/experiments/parallel.py). An evaluation needs a learned hypothesis, so the batch
is the teacher's tool on random layouts (episode k on layout k, as an evaluation draws them), each episode at
most `duration` simulated seconds. The wall time of the Ray batch includes starting Ray and its workers."""

import time

from diagrams.experiments.episode import EpisodeRun
from diagrams.experiments.parallel import Workers, scenario_from_text, scenario_text
from diagrams.experiments.randomize import randomized_scenario
from diagrams.experiments.teacher import tool_chooser
from diagrams.scenario import Scenario

EPISODES = 4
WORKER_COUNTS = (1, 2)


def teacher_episode(scenario_yaml: str, layout: int, time_limit: float) -> str:
    configuration = randomized_scenario(scenario_from_text(scenario_yaml), layout)
    run = EpisodeRun(configuration, choose=tool_chooser(configuration, None))
    result = run.run(time_limit).result
    run.close()
    return result


def bench_workers(scenario: Scenario, duration: float, episodes: int = EPISODES) -> dict:
    text = scenario_text(scenario)
    rows = {}
    for count in WORKER_COUNTS:
        start = time.perf_counter()
        with Workers(count) as workers:
            outcomes = workers.map(teacher_episode, [(text, k, duration) for k in range(episodes)])
        wall = time.perf_counter() - start
        rows[f"workers_{count}"] = {"workers": count, "episodes": episodes, "time_limit_s": duration, "wall_s": wall,
                                    "episodes_per_minute": 60 * episodes / wall, "outcomes": outcomes}
    return rows
