"""Solve one energy case by shooting from a cold start (rule solve)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.solve import solve

run(globals()["snakemake"], solve)
