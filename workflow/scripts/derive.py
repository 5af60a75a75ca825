"""Derive the reduced TPBVP of the configured model (rule derive)."""

from brachistochrone.pipeline.derive import derive
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], derive)
