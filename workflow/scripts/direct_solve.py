"""Direct transcription of one case under one model, with mesh refinement (rule direct_solve)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.direct import direct_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    p, out = snakemake.params, snakemake.output
    direct_task(
        snakemake.wildcards.case,
        snakemake.wildcards.variant,
        p.physical,
        p.boundary,
        snakemake.input.get("critical"),
        out.record,
        out.mesh,
    )
