"""One chunk of the multistart of one model and case (rule direct_multistart)."""

from brachistochrone.pipeline.direct import direct_multistart
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], direct_multistart)
