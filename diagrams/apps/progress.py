"""The log of a long command: one line per trial or episode, and, when stdout is a terminal, a tqdm bar with an
ETA below the lines. Elsewhere (a file, a pipe, CI, tests) the log is the plain lines alone."""

import sys

from tqdm import tqdm


class Progress:
    """`line(text)` logs a line; `advance()` or `reach(n)` moves the bar. Use it as a context manager."""

    def __init__(self, total: int, unit: str, description: str = ""):
        self.bar = (tqdm(total=total, unit=unit, desc=description, file=sys.stdout, dynamic_ncols=True, leave=False)
                    if sys.stdout.isatty() else None)

    def line(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(text, file=sys.stdout)
        else:
            print(text, flush=True)

    def advance(self, steps: int = 1) -> None:
        if self.bar is not None:
            self.bar.update(steps)

    def reach(self, done: int) -> None:
        if self.bar is not None and done > self.bar.n:
            self.bar.update(done - self.bar.n)

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exception) -> None:
        if self.bar is not None:
            self.bar.close()
