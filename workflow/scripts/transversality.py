"""Transversality at t0, eqs. (28)-(34), for every case of both models (rule transversality)."""

from brachistochrone.pipeline.crosschecks import transversality
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], transversality)
