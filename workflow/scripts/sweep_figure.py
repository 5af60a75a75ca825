"""Figure of the energy sweep (rule sweep_figure)."""

from brachistochrone.pipeline.crosschecks import sweep_figure
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], sweep_figure)
