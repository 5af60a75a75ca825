"""One chunk of a map for one model (rule map_chunk)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.maps import map_chunk

run(globals()["snakemake"], map_chunk)
