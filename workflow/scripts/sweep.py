"""Energy sweep by continuation from low to the critical energy (rule sweep)."""

from brachistochrone.pipeline.crosschecks import sweep
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], sweep)
