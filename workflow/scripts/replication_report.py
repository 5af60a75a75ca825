"""Write paper_figures/REPLICATION.md from the results (rule replication_report)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.reports import replication_report

run(globals()["snakemake"], replication_report)
