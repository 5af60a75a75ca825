"""Collect a parameter study into one table (rule study_summary)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.study import study_summary

run(globals()["snakemake"], study_summary)
