# The reports of the default run: REPLICATION.md, every finding with its number (with the
# direct method's comparison once that has been made: then `snakemake -j2` refreshes it; before,
# its section says that it was not evaluated), and ERRATUM.md, every departure of the printed
# text. The figures of the replication report (PNG), each with its caption in workflow/report/.
REPORT_FIGURES = [
    path(entry, figtree=FIGURES, ext="png")
    for entry in (
        *catalog.PAPER_FIGURES,
        catalog.SWEEP_FIGURE,
        catalog.PRINTED_VS_CORRECTED,
        catalog.REALIZATION_FIGURE,
    )
]
REPORT_CAPTIONS = [own(f"workflow/report/{Path(f).stem}.rst") for f in REPORT_FIGURES]
# The reports are the compared run's (the paper's system, its model as printed): the
# corrected paper is its derived equations' (DERIVED_TREE, common.smk), drawn in this folder.
CORRECTED_FIGURES = next(f for f, tree in PLAN.figtrees.items() if tree == DERIVED_TREE)


rule replication_report:
    input:
        unpack(direct_inputs),
        unpack(multistart_inputs),
        package=package_sources("replication_report.py"),
        table1_vs_paper=path(catalog.TABLE1_VS_PAPER),
        critical=path(catalog.CRITICAL_ENERGY, tree=RESULTS),
        critical_variant=path(catalog.CRITICAL_ENERGY, tree=DERIVED_TREE),
        variants=path(catalog.VARIANTS),
        transversality=path(catalog.TRANSVERSALITY),
        claims=path(catalog.CLAIMS),
        sweep=path(catalog.SWEEP, tree=RESULTS),
        realization=path(catalog.REALIZATION),
        parameter_fit=path(catalog.PARAMETER_FIT),
        parameter_directions=path(catalog.PARAMETER_DIRECTIONS),
        figures=REPORT_FIGURES,
        captions=REPORT_CAPTIONS,
    output:
        report=report(
            path(catalog.REPLICATION),
            caption="../report/replication.rst",
            category="Findings",
        ),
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


rule erratum:
    input:
        unpack(direct_inputs),
        unpack(bounded_inputs),
        package=package_sources("erratum.py"),
        table1_vs_paper=path(catalog.TABLE1_VS_PAPER),
        critical=path(catalog.CRITICAL_ENERGY, tree=RESULTS),
        critical_variant=path(catalog.CRITICAL_ENERGY, tree=DERIVED_TREE),
        variants=path(catalog.VARIANTS),
        transversality=path(catalog.TRANSVERSALITY),
        claims=path(catalog.CLAIMS),
        sweep=path(catalog.SWEEP, tree=RESULTS),
        realization=path(catalog.REALIZATION),
        corrected_table1=path(catalog.TABLE1, figtree=CORRECTED_FIGURES),
        parameter_fit=path(catalog.PARAMETER_FIT),
        parameter_directions=path(catalog.PARAMETER_DIRECTIONS),
        derivation_facts=path(catalog.DERIVATION_FACTS),
    output:
        erratum=report(
            path(catalog.ERRATUM), caption="../report/erratum.rst", category="Findings"
        ),
    log:
        log("erratum"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/erratum.py"
