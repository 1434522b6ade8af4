# Two entry points for a fresh clone: `make demo` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PIP    := $(BIN)/python -m pip

.PHONY: demo test bench browser clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip

# What the README's examples use: vmpin and matplotlib for `--plot` (the plot extra).
$(VENV)/.installed-run: pyproject.toml | $(BIN)/python
	$(PIP) install -q -e '.[plot]'
	touch $@

$(VENV)/.installed-dev: pyproject.toml | $(BIN)/python
	$(PIP) install -q -e '.[dev]'
	touch $@ $(VENV)/.installed-run

demo: $(VENV)/.installed-run
	$(BIN)/vmpin check falcon_bravo7_no_ee

# Headless Chromium for the viewer tests (Debian packages; needs root or sudo).
browser:
	@command -v chromium >/dev/null 2>&1 || { \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q chromium chromium-driver; }

# The whole suite (numba route, what `pip install vmpin` runs), then the core references
# again on the numpy route (VMPIN_NO_NUMBA=1: the readable twin the kernels are tested against).
test: $(VENV)/.installed-dev browser
	VMPIN_FAST=1 $(BIN)/python -m pytest -q
	VMPIN_FAST=1 VMPIN_NO_NUMBA=1 $(BIN)/python -m pytest -q -p no:cacheprovider \
	  tests/test_formulations.py tests/test_body.py tests/test_references.py tests/test_readme.py \
	  tests/test_simulate.py tests/test_simulate_water.py tests/test_link_sums.py tests/test_spectrum.py

$(VENV)/.installed-bench: pyproject.toml | $(BIN)/python
	$(PIP) install -q -e '.[dev,bench]'
	touch $@ $(VENV)/.installed-dev $(VENV)/.installed-run

# Regenerate benchmarks/results (both routes, the scaling fit, memory, start-up, check wall
# time) and the README table. On a quiet machine: ratios on a shared one are noisy.
bench: $(VENV)/.installed-bench
	$(BIN)/python benchmarks/run.py
	VMPIN_NO_NUMBA=1 $(BIN)/python benchmarks/run.py
	$(BIN)/python benchmarks/scaling.py
	$(BIN)/python benchmarks/memory.py
	$(BIN)/python benchmarks/startup.py
	$(BIN)/python benchmarks/check_time.py
	$(BIN)/python benchmarks/make_table.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
