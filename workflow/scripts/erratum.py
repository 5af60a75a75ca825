"""Every departure of the printed text, with the number that decides it (rule erratum)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.reports import erratum

run(globals()["snakemake"], erratum)
