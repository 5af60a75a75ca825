# Independent direct method (CasADi + IPOPT) for every case and both model variants, and its
# comparison with the indirect extremals: a separate target group, `snakemake -j2 direct` (the
# optional extra casadi). The replication report is part of the default run: it holds the
# direct method's comparison once that has been made (then `snakemake -j2` refreshes it), and
# says that it was not evaluated before. The figures of the report (PNG), each with its
# caption in workflow/report/.
REPORT_FIGURES = [
    path(entry, figtree=FIGURES, ext="png")
    for entry in (
        *catalog.PAPER_FIGURES,
        catalog.SWEEP_FIGURE,
        catalog.REALIZATION_FIGURE,
    )
]
REPORT_CAPTIONS = [f"workflow/report/{Path(f).stem}.rst" for f in REPORT_FIGURES]


rule direct:
    input:
        final_output(["direct"]),


rule direct_solve:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("direct_solve.py"),
    output:
        record=path(catalog.DIRECT_RECORD),
        mesh=path(catalog.DIRECT_MESH),
    log:
        log("direct_{variant}_E0={case}"),
    wildcard_constraints:
        variant="|".join(MODELS),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
    script:
        "../scripts/direct_solve.py"


rule direct_compare:
    input:
        package=package_sources("direct_compare.py"),
        records=paths(catalog.DIRECT_RECORD, variant=PLAN.direct_models, case=CASES),
        variants=path(catalog.VARIANTS),
        transversality=path(catalog.TRANSVERSALITY),
        codes=paths(catalog.DERIVED_CODE, tree=TREES),
    output:
        comparison=report(
            path(catalog.DIRECT_COMPARISON),
            caption="../report/direct_vs_indirect.rst",
            category="Audit",
        ),
    log:
        log("direct_compare"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/direct_compare.py"


def direct_inputs(wildcards):
    """The direct method's comparison, if this run has made the direct solves of its cases."""
    records = paths(catalog.DIRECT_RECORD, variant=PLAN.direct_models, case=CASES)
    if all(Path(p).is_file() for p in records):
        return {"direct": path(catalog.DIRECT_COMPARISON)}
    return {}


rule replication_report:
    input:
        unpack(direct_inputs),
        package=package_sources("replication_report.py"),
        table1_vs_paper=path(catalog.TABLE1_VS_PAPER),
        critical=path(catalog.CRITICAL_ENERGY, tree=RESULTS),
        critical_variant=path(catalog.CRITICAL_ENERGY, tree=VARIANT),
        variants=path(catalog.VARIANTS),
        transversality=path(catalog.TRANSVERSALITY),
        claims=path(catalog.CLAIMS),
        sweep=path(catalog.SWEEP, tree=RESULTS),
        realization=path(catalog.REALIZATION),
        figures=REPORT_FIGURES,
        captions=REPORT_CAPTIONS,
    output:
        report=path(catalog.REPLICATION),
        numbers=path(catalog.REPLICATION_NUMBERS),
    log:
        log("replication_report"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/replication_report.py"


rule replication:
    input:
        path(catalog.REPLICATION),
