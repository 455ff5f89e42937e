"""The report page of a run, DIR/report.html: what the robot saw, chose and learned, or how a learned model did.

Every page is one self-contained HTML file built from the Jinja2 templates beside this module (templates/: one
base, one per kind of run): its images are embedded as data URIs, its plots inline SVG, it has no script and loads
nothing from the network; its only links are relative ones to files beside it (Meshcat replays, full-size images,
the seeds' own pages). `write_report(DIR)` builds it from what DIR holds, whichever run made it:

A learning run (`tooluse learn`)   result.json, hypothesis.pl, learning_curve.png, NAME_selection.png and, with
                                   --record, NAME.html for each attempt (NAME: learning.attempt_name);
                                   the page is learning.py's.
An evaluation (`tooluse evaluate`) evaluation.json and the first look of each episode that did not succeed
                                   (evaluation.first_look_name); evaluation.py's.
A multi-seed learning run          summary.json, trials_histogram.png and seed-NN/, one learning run per seed (the
  (`tooluse learn --seeds A-B`)    summary's `folder`); seeds.py's, after each seed's own page.
A design (`tooluse design`)        design.json, design.png, tool.stl, tool.yaml, outcome.json and, with --record,
                                   replay.html; design.py's.

The pages show what the files hold: a field is shown when it is there, fields they do not know are listed by
their names' conventions (pieces.field_value), and nothing reads None, NaN or raw JSON.
"""

from pathlib import Path

import jinja2

from diagrams.apps.report import design, evaluation, learning, seeds
from diagrams.apps.report.pieces import ReportError, literals, read_json

__all__ = ["REPORT", "ReportError", "attempts", "literals", "render", "write_report"]

REPORT = "report.html"
attempts = learning.attempts
# The file that tells each kind of run, in the order they are looked for, and the page it gets.
KINDS = (("summary.json", seeds.context, "seeds.html"), ("result.json", learning.context, "learning.html"),
         ("evaluation.json", evaluation.context, "evaluation.html"), ("design.json", design.context, "design.html"))


def write_report(directory: Path) -> list[Path]:
    """Writes DIR/report.html from the run in DIR (and, for a multi-seed run, each seed's page first); returns
    the pages written."""
    directory = Path(directory)
    if not directory.is_dir():
        raise ReportError(f"{str(directory)!r} is not a directory")
    for name, context, template in KINDS:
        if (directory / name).exists():
            data = read_json(directory / name)
            written = []
            if name == "summary.json":
                for seed_dir in seeds.seed_dirs(directory, data):
                    if (seed_dir / "result.json").exists():
                        written += write_report(seed_dir)
            (directory / REPORT).write_text(render(template, **context(directory, data)))
            return [*written, directory / REPORT]
    raise ReportError(f"{str(directory)!r} holds no {', '.join(name for name, _, _ in KINDS[:-1])} or "
                      f"{KINDS[-1][0]} to report on")


_environment = jinja2.Environment(loader=jinja2.PackageLoader("diagrams.apps.report", "templates"),
                                  autoescape=True, undefined=jinja2.StrictUndefined, trim_blocks=True,
                                  lstrip_blocks=True)


def render(template: str, **context) -> str:
    return _environment.get_template(template).render(**context)
