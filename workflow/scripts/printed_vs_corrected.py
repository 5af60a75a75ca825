"""Figure of the printed model against the consistent one (rule printed_vs_corrected)."""

from brachistochrone.pipeline.crosschecks import printed_vs_corrected
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], printed_vs_corrected)
