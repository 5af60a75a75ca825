"""Both model variants side by side per energy (rule variants)."""

from brachistochrone.pipeline.audit import variants
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], variants)
