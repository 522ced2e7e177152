# Two entry points, each self-contained on a fresh machine: `make demo`, `make test`.
# `make demo` installs humpsim and what it needs to run; `make test` adds the test tools and
# the Dask extra (the test suite runs a study on a local Dask cluster).
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
BASE := $(VENV)/.installed-base
TESTING := $(VENV)/.installed-test

.PHONY: demo test venv clean

$(BASE): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e .
	touch $(BASE)

$(TESTING): $(BASE)
	$(BIN)/pip install --quiet -e '.[test,cluster]'
	touch $(TESTING)

venv: $(BASE)

demo: $(BASE)
	$(BIN)/humpsim paper --out out/paper
	$(BIN)/humpsim run scenarios/corridor.toml --out out/corridor --overwrite
	@echo
	@echo "Results in out/paper and out/corridor. To call humpsim yourself, activate the"
	@echo "environment first:  . .venv/bin/activate   (or call .venv/bin/humpsim)"

# Lint and types first (fast), then every test, the slow ones too (`pytest -m "not slow"` skips
# those for a quick local run).
test: $(TESTING)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/pytest -q

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache .mypy_cache
