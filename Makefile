# Quick start: `make replicate` (venv with the runtime + the full pipeline) and `make test`
# (venv with the development tools and the extras + lint + tests). requirements/ holds the
# only pinned versions: runtime.txt, dev.txt (runtime + direct + tools; make test adds the slurm
# extra beside the venv), direct.txt and slurm.txt (the optional extras of pyproject.toml).
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
REQ := requirements

.PHONY: venv venv-dev venv-direct venv-slurm replicate direct test test-systems test-fast lint verify readme clean

# One venv; each stamp in it says which requirements file it holds, so nothing is installed
# again while its file is unchanged. A changed runtime.txt makes the venv anew (no package
# of an older lock stays behind); the extras and tools are added on top.
$(VENV)/.runtime: $(REQ)/runtime.txt
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -r $(REQ)/runtime.txt
	touch $@

# The package itself, editable, without dependencies (the requirements files pin them).
$(VENV)/.package: $(VENV)/.runtime pyproject.toml
	$(BIN)/pip install --quiet --no-deps -e .
	touch $@

$(VENV)/.%: $(REQ)/%.txt $(VENV)/.package
	$(BIN)/pip install --quiet -r $<
	touch $@

# dev.txt includes the direct extra: its stamp is set too.
$(VENV)/.dev: $(REQ)/dev.txt $(REQ)/direct.txt $(VENV)/.package
	$(BIN)/pip install --quiet -r $<
	touch $(VENV)/.direct $@

# The slurm extra of the tests, beside the venv's site-packages, not in it: where pandas is
# importable Snakemake imports it at every start (to hash params that may be data frames), and
# so does the SLURM plugin, 0.7 s of CPU that each of the ~50 snakemake runs of the tests would
# pay. tests/test_slurm.py puts this folder on PYTHONPATH (tests/sandbox.py, SLURM_EXTRA).
# Only slurm.txt's own pins (its -r runtime.txt is the venv), without their dependencies (all
# in the runtime).
SLURM_EXTRA := $(VENV)/slurm-extra
$(VENV)/.slurm-extra: $(REQ)/slurm.txt $(VENV)/.package
	rm -rf $(SLURM_EXTRA)
	$(BIN)/pip install --quiet --no-deps --target $(SLURM_EXTRA) \
		$$(grep -E '^[A-Za-z0-9].*==' $<)
	touch $@

venv: $(VENV)/.package
venv-dev: $(VENV)/.dev
venv-direct: $(VENV)/.direct
venv-slurm: $(VENV)/.slurm

replicate: venv
	$(BIN)/snakemake -j2

# The independent direct method of the audit (needs the `direct` extra, casadi); then the
# default run, whose replication report holds the direct method's section once it is made.
direct: venv-direct
	$(BIN)/snakemake -j2 direct
	$(BIN)/snakemake -j2

lint: venv-dev
	$(BIN)/ruff check src workflow tests $(wildcard benchmarks)
	$(BIN)/ruff format --check src workflow tests $(wildcard benchmarks)
	$(BIN)/snakefmt --check Snakefile workflow/rules
	$(BIN)/snakemake --lint

# Two pytest-xdist workers: the workflow tests are Snakemake runs with serial stretches, and
# one process leaves a core idle a third of the time. Each worker takes whole modules; a run
# that modules share is made once, by the first worker that needs it (tests/sandbox.py,
# made_once).
# The modules that run the pipeline several times go first, longest first, so that the two
# workers end together: pytest-xdist hands out whole modules (loadfile) in collection order,
# which --no-loadscope-reorder keeps (by default it hands out the modules of most tests first).
LONG_TESTS := $(patsubst %,tests/test_%.py,slurm readme_commands determinism integrity workflow \
	staleness maps_workflow norows_workflow failures config_errors)
TESTS := $(LONG_TESTS) $(filter-out $(LONG_TESTS),$(sort $(wildcard tests/test_*.py)))

test: venv-dev $(VENV)/.slurm-extra lint
	$(BIN)/pytest -n 2 --dist loadfile --no-loadscope-reorder -m "not systems" $(TESTS)

# The whole chain of each described system (config/systems/ and one written by the test), each
# from clean in a copy of the repository (marker `systems`): minutes, so apart from make test.
test-systems: venv-dev
	$(BIN)/pytest -n 2 --dist loadgroup -m systems tests/test_systems_workflow.py

# The unit and property tests: not the ones that run the Snakemake pipeline (marker
# `workflow`) nor the few unit tests of several seconds (marker `slow`); within a minute.
test-fast: venv-dev
	$(BIN)/pytest -n 2 -m "not workflow and not slow"

# The generated sections: README.md's findings from the default run's artifacts (snakemake -j2
# first) and benchmarks/README.md's performance tables from results/benchmarks.csv
# (benchmarks/run.py; where it is absent the tables stay as they are, and the step says so).
readme: venv
	$(BIN)/python -m brachistochrone.reporting.readme --write \
		--benchmarks results/benchmarks.csv --tables benchmarks/README.md results README.md

# Check the stored results (manifests, records, boundary residuals) without rebuilding.
verify: venv
	$(BIN)/python -m brachistochrone.pipeline.verify results

clean:
	rm -rf results paper_figures .snakemake
