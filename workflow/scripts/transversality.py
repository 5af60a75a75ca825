"""Transversality at t0, eqs. (28)-(34), for every case of both models (rule transversality)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.transversality import transversality_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    i = snakemake.input
    transversality_task(i.codes, i.solutions, i.trajectories, snakemake.output[0])
