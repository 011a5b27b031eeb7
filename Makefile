# Two commands on a fresh machine: `make run` and `make test`. Each builds .venv from nothing.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run thesis test lint bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[dev]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/pathfleet run experiments/tradeoff.toml --out results/tradeoff --force-new
	$(BIN)/pathfleet report results/tradeoff
	$(BIN)/pathfleet run experiments/city.toml --out results/city --force-new
	$(BIN)/pathfleet report results/city

thesis: $(STAMP)
	$(BIN)/pathfleet thesis --noise --out results/thesis

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/pytest -q -n 2 --dist loadfile -m "not slow and not realtime"
	$(BIN)/pytest -q -m "realtime and not slow"  # the truck's real-time loops: with a core to themselves

lint: $(STAMP)
	$(BIN)/ruff check .

bench: $(STAMP)
	$(BIN)/python benchmarks/agent_step.py

clean:
	rm -rf $(VENV)
