"""Batches of independent runs (an evaluation's episodes, a multi-seed learn's learning runs) on worker processes
with Ray: on this machine's cores, or on a Ray cluster.

`Workers(count, address).map(function, arguments)` calls `function(*args)` for every tuple of `arguments` and
returns the results in the order of the arguments, whatever order they finished in: a batch whose runs take
their seeds from their indices gives the same results for any number of workers.
- One worker and no address: the runs go one after the other in this process, without Ray (starting Ray and
  its worker processes costs seconds that a single run does not need).
- Otherwise every run is a Ray task. With no address Ray starts a private instance on this machine with `count`
  CPUs (no dashboard, the workers' output kept off the terminal); with `address` (HOST:PORT of a head started
  with `ray start --head`) it joins that cluster, and at most `count` runs are under way at once (as many as
  the cluster has CPUs when count is None).
- A run whose worker process dies (killed, out of memory, its node lost) is run again by Ray, up to MAX_RETRIES
  times, from its arguments: it is never lost, and since only a finished run returns a result it is never
  counted twice. A run that raises is not run again: its exception is raised here.

A scenario crosses to a worker as YAML text (`scenario_text`, `scenario_from_text`): Drake's config structs do
not pickle.
"""

import logging
import os
import socket
from collections.abc import Callable

from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

from diagrams.scenario import Scenario
from diagrams.scenario_loading import with_task_scene

MAX_RETRIES = 3  # reruns of a run whose worker died
POLL_S = 0.5  # seconds between two calls of map's `poll` while runs are under way
CONNECT_TIMEOUT_S = 5.0


class WorkersError(Exception):
    """Ray could not start, the cluster could not be joined, or a run's worker died more than MAX_RETRIES times;
    the message says which."""


def scenario_text(scenario: Scenario) -> str:
    return yaml_dump_typed(scenario)


def scenario_from_text(text: str) -> Scenario:
    return with_task_scene(yaml_load_typed(schema=Scenario, data=text))


class Workers:
    """Where a batch of runs goes (see the module's doc). Use it as a context manager: Ray, if it is used, starts
    when the first run or shared object needs it (so that bad input fails before) and is shut down on exit."""

    def __init__(self, count: int | None = 1, address: str | None = None):
        if count is not None and count < 1:
            raise WorkersError(f"--workers must be at least 1, got {count}")
        self.count, self.address = count, address
        self.uses_ray = address is not None or (count or 1) > 1
        self.limit = count or 1  # runs under way at once
        self._started = False

    def __enter__(self) -> "Workers":
        return self

    def __exit__(self, *exception) -> None:
        if self._started:
            import ray

            ray.shutdown()
            self._started = False

    def _start_ray(self) -> None:
        if self._started:
            return
        self._started = True
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # no usage-statistics notice on the terminal
        import ray

        quiet = {"include_dashboard": False, "log_to_driver": False, "logging_level": logging.ERROR}
        if self.address is None:
            try:
                ray.init(address="local", num_cpus=self.count, **quiet)
            except Exception as error:  # whatever stopped Ray, the user gets its first line
                raise WorkersError(f"Ray could not start on this machine: {_first_line(error)}") from None
            return
        check_reachable(self.address)
        try:
            ray.init(address=self.address, **{k: v for k, v in quiet.items() if k != "include_dashboard"})
        except Exception as error:  # as above
            raise WorkersError(f"--address {self.address}: could not join the Ray cluster: "
                               f"{_first_line(error)}") from None
        if self.count is None:
            self.limit = max(1, int(ray.cluster_resources().get("CPU", 1)))

    def shared(self, cls, *args):
        """An object the runs share, such as a journal they report to: a Ray actor (on no CPU of its own) when the
        runs are Ray tasks, else the object itself. Call its methods with `ask` or `tell`."""
        if not self.uses_ray:
            return cls(*args)
        self._start_ray()
        import ray

        return ray.remote(num_cpus=0)(cls).remote(*args)

    def map(self, function: Callable, arguments: list[tuple], done: Callable[[int, object], None] = lambda i, r: None,
            poll: Callable[[], None] = lambda: None) -> list:
        """The results of function(*args) for every tuple of `arguments`, in their order. `done(index, result)` is
        called as each run finishes; `poll()` about every POLL_S seconds while Ray tasks are under way."""
        if not self.uses_ray:
            results = []
            for index, args in enumerate(arguments):
                results.append(function(*args))
                done(index, results[-1])
            return results
        self._start_ray()
        import ray

        task = ray.remote(num_cpus=1, max_retries=MAX_RETRIES, retry_exceptions=False)(function)
        results = [None] * len(arguments)
        waiting = list(enumerate(arguments))
        running: dict = {}
        # Ray's pattern for a bounded number of tasks in flight: submit as earlier ones finish (ray.wait).
        while waiting or running:
            while waiting and len(running) < self.limit:
                index, args = waiting.pop(0)
                running[task.remote(*args)] = index
            finished, _ = ray.wait(list(running), num_returns=1, timeout=POLL_S)
            poll()
            for ref in finished:
                index = running.pop(ref)
                results[index] = _result(ref, index)
                done(index, results[index])
        return results


def ask(shared, method: str, *args):
    """The value of shared.method(*args), whether `shared` is a Ray actor or the object itself."""
    call = getattr(shared, method)
    if hasattr(call, "remote"):
        import ray

        return ray.get(call.remote(*args))
    return call(*args)


def tell(shared, method: str, *args) -> None:
    """Calls shared.method(*args) without waiting for it (a Ray actor runs the calls of one caller in order)."""
    call = getattr(shared, method)
    if hasattr(call, "remote"):
        call.remote(*args)
    else:
        call(*args)


def check_reachable(address: str) -> None:
    """Fails at once, instead of Ray's minutes of retrying, if nothing listens at HOST:PORT."""
    host, _, port = address.rpartition(":")
    try:
        socket.create_connection((host, int(port)), timeout=CONNECT_TIMEOUT_S).close()
    except (OSError, ValueError) as error:
        raise WorkersError(f"--address {address}: no Ray cluster answers there ({error})") from None


def _result(ref, index: int):
    import ray

    try:
        return ray.get(ref)
    except ray.exceptions.RayTaskError as error:
        raise error.cause from None  # the run's own exception, raised as if it had run here
    except ray.exceptions.RayError as error:
        raise WorkersError(f"run {index} was lost: its worker died in each of its {MAX_RETRIES + 1} attempts "
                           f"({_first_line(error)})") from None


def _first_line(error: Exception) -> str:
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__
