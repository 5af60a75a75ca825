"""Write the SHA-256 manifest of every artifact (rule manifest)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.manifest import manifest

run(globals()["snakemake"], manifest)
