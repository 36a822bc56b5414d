# beerepro — every target builds its own virtual environment first.
PYTHON ?= python3.11
# setuptools' boxed "Editable installation" warning is noise on every fresh setup
export PYTHONWARNINGS := ignore:::setuptools.command.editable_wheel
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
export MPLBACKEND := Agg

.PHONY: install test test-fast test-min test-latest lock all-figures report check-claims mutations bench clean distclean

$(BIN)/python:
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found (set PYTHON=...)" >&2; exit 2; }
	$(PYTHON) -m venv $(VENV)

# the exact versions of requirements-lock.txt: CI builds what was tested (make test-latest for the newest)
LOCK := requirements-lock.txt
# numba's kernels compiled (or loaded from numba's cache) in one process: part of the build, and before the
# tests, so that neither the first test to use them nor each of two test workers compiles them
WARM_KERNELS := $(BIN)/python -c "from beerepro.physics.dynamics import kernels; kernels.warm(); \
	from beerepro.physics.stability import eq62; eq62.compiled_kernels()"
$(STAMP): $(BIN)/python pyproject.toml $(LOCK)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c $(LOCK) -e '.[dev]'
	$(WARM_KERNELS)
	@touch $(STAMP)

install: $(STAMP)

# the whole suite on two workers (pytest-xdist). loadfile keeps a test file on one worker, so a module
# fixture runs once: with --dist load, test_identify.py's search ran on both (69 s CPU against 37 s)
# (XDIST="-n auto --dist loadfile" on a machine with more cores; XDIST= runs serially)
XDIST ?= -n 2 --dist loadfile
test: $(STAMP)
	@$(WARM_KERNELS)
	$(BIN)/python -m pytest $(XDIST)

# the inner loop: everything but the tests marked slow (engine runs, subprocesses, numba compiles, Dask), on the
# same two workers (848 tests: 73 s serially, 40 s on two workers, measured on this machine when idle)
test-fast: $(STAMP)
	@$(WARM_KERNELS)
	$(BIN)/python -m pytest $(XDIST) -m "not slow"

# the suite against the lowest versions pyproject.toml allows (requirements-min.txt), in its own venv
VENV_MIN ?= .venv-min
test-min:
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found (set PYTHON=...)" >&2; exit 2; }
	test -x $(VENV_MIN)/bin/python || $(PYTHON) -m venv $(VENV_MIN)
	$(VENV_MIN)/bin/python -m pip install --quiet --upgrade pip
	$(VENV_MIN)/bin/python -m pip install --quiet -c requirements-min.txt -e '.[dev]'
	$(VENV_MIN)/bin/python -m pip check
	$(VENV_MIN)/bin/python -m pytest

# the suite against the newest versions pyproject.toml allows, ignoring the lock file, in its own venv
VENV_LATEST ?= .venv-latest
test-latest:
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found (set PYTHON=...)" >&2; exit 2; }
	test -x $(VENV_LATEST)/bin/python || $(PYTHON) -m venv $(VENV_LATEST)
	$(VENV_LATEST)/bin/python -m pip install --quiet --upgrade pip
	$(VENV_LATEST)/bin/python -m pip install --quiet --upgrade --upgrade-strategy eager -e '.[dev]'
	$(VENV_LATEST)/bin/python -m pip freeze --exclude-editable > $(VENV_LATEST)/versions.txt
	@grep -v '^#' $(LOCK) > $(VENV_LATEST)/locked.txt; diff $(VENV_LATEST)/locked.txt $(VENV_LATEST)/versions.txt \
	  > $(VENV_LATEST)/versions.diff && echo "the newest versions are the locked ones" || \
	  { echo "versions that differ from $(LOCK) (< locked, > newest):"; grep '^[<>]' $(VENV_LATEST)/versions.diff; }
	$(VENV_LATEST)/bin/python -m pytest

# rewrite requirements-lock.txt with the newest versions pyproject.toml allows (run make test-latest first)
lock:
	test -x $(VENV_LATEST)/bin/python || $(MAKE) test-latest
	{ sed -n '/^#/p' $(LOCK); $(VENV_LATEST)/bin/python -m pip freeze --exclude-editable; } > $(LOCK).new && mv $(LOCK).new $(LOCK)

all-figures: $(STAMP)
	$(BIN)/beerepro run --all
	$(BIN)/beerepro fragility --all --executor process
	$(BIN)/beerepro report
	@echo "figures: results/*/figures/   claims report: results/REPORT.md"

report: $(STAMP)
	$(BIN)/beerepro run --all
	$(BIN)/beerepro report

# every shipped experiment rerun in a scratch folder; exits 1 if a verdict moved from the baseline
check-claims: $(STAMP)
	@d=$$(mktemp -d) && $(BIN)/beerepro run --all --no-figures --executor process --results $$d && \
	  $(BIN)/beerepro report --results $$d --strict; rc=$$?; rm -rf $$d; exit $$rc

# each physics mutation of docs/mutations.md applied to a copy of the committed tree: the guard must catch it
mutations: $(STAMP)
	$(BIN)/python tools/mutations.py

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py

clean:
	rm -rf results/* .pytest_cache build *.egg-info
	find . -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV) $(VENV_MIN) $(VENV_LATEST)
