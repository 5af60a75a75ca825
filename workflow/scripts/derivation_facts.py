"""What the derivation of the paper's disk shows about eqs. (4), (7), (17), (37) (rule
derivation_facts)."""

from brachistochrone.pipeline.derive import derivation_facts
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], derivation_facts)
