"""Direct transcription of one case under one model, with mesh refinement (rule direct_solve)."""

from brachistochrone.tasks.direct import direct_task

snakemake = globals()["snakemake"]
p, out = snakemake.params, snakemake.output
direct_task(
    snakemake.wildcards.case,
    snakemake.wildcards.variant,
    p.physical,
    p.boundary,
    snakemake.input.get("critical"),
    out.record,
    out.mesh,
    snakemake.log[0],
)
