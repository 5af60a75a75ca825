"""Check the paper's statements against the computed cases (rule claims)."""

from brachistochrone.pipeline.analysis import claims
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], claims)
