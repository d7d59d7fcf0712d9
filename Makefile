# ctrlcheck: every target creates .venv and installs the package first.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: all venv demo test test-fast bench lint clean

all: test

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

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
	rm -rf $(VENV) .pytest_cache
