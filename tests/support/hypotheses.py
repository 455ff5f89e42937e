"""A learned hypothesis for the evaluation tests: the hypothesis.pl that `tooluse learn --scenario
models/scenarios/short.yaml --seed 0 --trials 8` wrote (converged after 5 trials; h_g: the hook at the back, on
the cube's side)."""

from pathlib import Path

SHORT_HYPOTHESIS = Path(__file__).with_name("short_hypothesis.pl")
