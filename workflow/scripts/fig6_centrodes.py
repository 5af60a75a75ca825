"""Figure 6: centrodes and the paths of A, B and C (rule fig6_centrodes)."""

from brachistochrone.pipeline.figures import fig6_centrodes
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], fig6_centrodes)
