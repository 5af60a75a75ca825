"""Write paper_figures/REPLICATION.md from the results (rule replication_report)."""

from brachistochrone.pipeline.direct import replication_report
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], replication_report)
