"""The printed model's bounded-control t_f of every case in one table (rule
direct_bounded_table)."""

from brachistochrone.pipeline.direct import direct_bounded_table
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], direct_bounded_table)
