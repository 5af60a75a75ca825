"""Both model variants side by side per energy (rule variants)."""

from brachistochrone.pipeline.crosschecks import variants
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], variants)
