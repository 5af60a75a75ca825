"""Solve one job of the parameter study: an energy at a mass rate k (rule study_solve)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.study import study_solve

run(globals()["snakemake"], study_solve)
