"""Locate the critical energy (rule critical_energy)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.solve import critical_energy

run(globals()["snakemake"], critical_energy)
