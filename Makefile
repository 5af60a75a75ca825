# Quick start: `make replicate` (venv + full pipeline) and `make test` (lint + tests).
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin

.PHONY: venv replicate test test-fast lint verify clean

$(BIN)/snakemake: requirements.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -r requirements.lock
	$(BIN)/pip install --quiet --no-deps -e .
	touch $@

venv: $(BIN)/snakemake

replicate: venv
	$(BIN)/snakemake -j2

lint: venv
	$(BIN)/ruff check src workflow tests $(wildcard benchmarks)
	$(BIN)/ruff format --check src workflow tests $(wildcard benchmarks)
	$(BIN)/snakefmt --check Snakefile workflow/rules
	$(BIN)/snakemake --lint

test: venv lint
	$(BIN)/pytest

test-fast: venv
	$(BIN)/pytest -m "not workflow"

# Check the stored results (manifests, records, boundary residuals) without rebuilding.
verify: venv
	$(BIN)/python -m brachistochrone.pipeline.verify results

clean:
	rm -rf results paper_figures .snakemake
