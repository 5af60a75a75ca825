"""Collect a parameter study into one table (rule study_summary)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.study import study_summary_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    study_summary_task(snakemake.input.solutions, snakemake.output[0])
