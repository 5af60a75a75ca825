"""Collect a parameter study into one table (rule study_summary)."""

from brachistochrone.tasks.study import study_summary_task

snakemake = globals()["snakemake"]
study_summary_task(snakemake.input.solutions, snakemake.output[0])
