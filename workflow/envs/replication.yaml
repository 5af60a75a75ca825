# The software of every rule, pinned: documentation of the environment, and what
# `snakemake --lint` asks each rule to name. The pipeline does not use conda at run time: it
# runs in the venv made from requirements/runtime.txt and requirements/direct.txt (`make venv`), with the package installed from
# this repository (`pip install --no-deps -e .`). The pins below are those of
# requirements/runtime.txt and requirements/direct.txt; tests/test_defaults.py fails if the two drift apart. casadi is used by
# the direct method of the audit only (target `direct`).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - numpy=2.4.6
  - scipy=1.17.1
  - sympy=1.14.0
  - matplotlib=3.11.2
  - jsonschema=4.26.0
  - jinja2=3.1.6
  - pyyaml=6.0.4
  - snakemake=9.27.1
  - casadi=3.8.2
