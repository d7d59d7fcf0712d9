# ctrlcheck: every target creates .venv and installs the package first.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# exact versions of every package .venv holds (runtime dependencies resolved, test and lint
# tools): `make lock` refreshes it; pyproject.toml keeps the open ranges users install from
CONSTRAINTS := constraints.txt
# the throwaway venv `make lock` resolves in (removed afterwards)
LOCK_VENV ?= $(or $(TMPDIR),/tmp)/ctrlcheck-lock-venv

.PHONY: all venv lock demo test test-fast bench lint clean

all: test

# reinstalls when pyproject.toml or the constraints change (a fresh clone, CI, after a merge)
$(STAMP): pyproject.toml $(CONSTRAINTS)
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -c $(CONSTRAINTS) pip setuptools
	$(BIN)/python -m pip install --quiet -c $(CONSTRAINTS) -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

# refresh constraints.txt: the newest releases that satisfy pyproject.toml's ranges, resolved
# in a throwaway venv (not .venv), written to a temporary file and moved into place (atomic);
# then `make test` reinstalls .venv from it and shows whether the new versions pass
lock:
	rm -rf $(LOCK_VENV)
	$(PY) -m venv $(LOCK_VENV)
	$(LOCK_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(LOCK_VENV)/bin/python -m pip install --quiet --upgrade -e '.[test]'
	{ echo "# Exact versions for .venv (make venv / make test / CI): written by make lock;"; \
	  echo "# do not edit by hand. Python $$($(LOCK_VENV)/bin/python -c 'import platform; print(platform.python_version())')."; \
	  $(LOCK_VENV)/bin/python -m pip freeze --all --exclude-editable | grep -v '^ctrlcheck=='; \
	} > $(CONSTRAINTS).tmp
	mv $(CONSTRAINTS).tmp $(CONSTRAINTS)
	rm -rf $(LOCK_VENV)

# verify every bundled spec and regenerate reports/ (byte-identical for the same code and specs:
# --no-timing keeps wall times out of verify.json); a bad spec (exit 2) or a crash stops the
# demo, failed (1) or inconclusive (3) checks are part of what the reports show
demo: $(STAMP)
	$(BIN)/ctrlcheck verify specs/ --report reports/ --json reports/verify.json --no-timing \
	  --junit reports/junit.xml; rc=$$?; test $$rc -eq 0 -o $$rc -eq 1 -o $$rc -eq 3

test: lint
	$(BIN)/python -m pytest -q

# the edit-test loop: every test not marked slow (tests over ~1.5 s carry @pytest.mark.slow)
# the edit-test loop: every test not marked slow, on every core (pytest-xdist)
test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow" -n auto

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py

# ruff (incl. numpydoc D rules on src/), mypy --strict on src/ (config in pyproject.toml), and
# the import-layer contract; `make test` runs it first
lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks
	$(BIN)/mypy src
	$(BIN)/lint-imports

clean:
	rm -rf $(VENV) .pytest_cache $(CONSTRAINTS).tmp
