"""Write the provenance record of the run (rule provenance)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.manifest import provenance

run(globals()["snakemake"], provenance)
