"""The multistart's table and its verdict per model and case (rule direct_multistart_verdicts)."""

from brachistochrone.pipeline.direct import direct_multistart_verdicts
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], direct_multistart_verdicts)
