# All set-up for a fresh Debian machine (run as root): system packages, the venv, the project.
# `make setup` is idempotent: it installs only what is missing.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
# SWI-Prolog for the abstract layer; the X/EGL/Mesa runtime that Drake's headless RenderEngineVtk loads;
# Chromium and its driver for the browser tests of the report page and the Meshcat replay.
APT_PACKAGES := swi-prolog-nox libx11-6 libsm6 libxt6 libglib2.0-0 libgomp1 \
                libegl1 libgl1 libopengl0 libegl-mesa0 libgl1-mesa-dri libglx-mesa0 \
                chromium chromium-driver
TASK ?= tube
# Each task's learning scenario: the paper's tube (default.yaml), or the reach task's (reach.yaml).
TASK_SCENARIO_tube := models/scenarios/default.yaml
TASK_SCENARIO_reach := models/scenarios/reach.yaml
SCENARIO ?= $(or $(TASK_SCENARIO_$(TASK)),$(error TASK must be tube or reach, got '$(TASK)'))
SEED ?= 0
OUT ?= runs/learn$(if $(filter-out tube,$(TASK)),-$(TASK))-seed$(SEED)

.PHONY: setup test lint pytest plunit simulate learn bench docs clean

setup: $(VENV)/.installed

.apt-stamp: Makefile
	@missing=""; for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "apt-get install:$$missing"; \
	  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	fi
	@touch $@

$(VENV)/.installed: pyproject.toml .apt-stamp
	@[ -x $(BIN)/python ] || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	@touch $@

lint: setup
	$(BIN)/ruff check diagrams systems tests models
	$(BIN)/lint-imports

plunit: setup
	@for t in prolog/*.plt; do [ -e "$$t" ] || continue; \
	  echo "plunit $$t"; swipl -q -g 'run_tests' -t halt "$$t" || exit 1; done

pytest: setup
	$(BIN)/pytest -q -n 2 --dist loadfile

test: lint plunit pytest

simulate: setup
	$(BIN)/tooluse simulate --scenario $(SCENARIO) --out runs/simulate --snapshot runs/simulate

# The paper's learning experiment (TASK=reach: the reach task's); run again with the same OUT, it resumes after the
# last finished trial.
learn: setup
	$(BIN)/tooluse learn --scenario $(SCENARIO) --seed $(SEED) --out $(OUT)

bench: setup
	$(BIN)/tooluse bench --scenario $(SCENARIO) --out runs/bench.json

# The screenshots in docs/ of each kind of report page, in headless Chromium at 1280 px wide: the pages of the
# recorded runs the tests render (tests/diagrams/apps/data/), made again from the templates as they are now.
REPORT_DATA := tests/diagrams/apps/data
docs: setup
	rm -rf runs/docs && mkdir -p runs/docs
	for kind in learn evaluation evaluation_models seeds design; do \
	  cp -r $(REPORT_DATA)/$$kind runs/docs/ && $(BIN)/tooluse report runs/docs/$$kind || exit 1; done
	$(BIN)/python tests/support/browser.py runs/docs/learn/report.html docs/report_learning.png 1280 900
	$(BIN)/python tests/support/browser.py runs/docs/learn/report.html#version-space docs/report_learning_version_space.png 1280 900
	$(BIN)/python tests/support/browser.py runs/docs/learn/report.html#trial_03 docs/report_learning_trial.png 1280 900
	$(BIN)/python tests/support/browser.py runs/docs/evaluation/report.html docs/report_evaluation.png 1280 900
	$(BIN)/python tests/support/browser.py runs/docs/evaluation_models/report.html docs/report_evaluation_models.png 1280 900
	$(BIN)/python tests/support/browser.py runs/docs/seeds/report.html docs/report_seeds.png 1280 900
	$(BIN)/python tests/support/browser.py runs/docs/design/report.html docs/report_design.png 1280 900

clean:
	rm -rf runs .pytest_cache .ruff_cache
