"""The printed model's bounded-control t_f at one case, every bound (rule direct_bounded)."""

from brachistochrone.pipeline.direct import direct_bounded
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], direct_bounded)
