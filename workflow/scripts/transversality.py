"""Transversality at t0, eqs. (28)-(34), for every case of both models (rule transversality)."""

from brachistochrone.tasks.transversality import transversality_task

snakemake = globals()["snakemake"]
i = snakemake.input
transversality_task(i.codes, i.solutions, i.trajectories, snakemake.output[0])
