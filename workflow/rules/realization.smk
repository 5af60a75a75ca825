# The paper's title claim: the real body of config/systems/paper.yaml rolled on its own centrodes, driven by gravity and thrust
# only, for every case of both models; and the table of all of them.


rule realization:
    input:
        package=package_sources("realization.py"),
        code=path(catalog.DERIVED_CODE),
        solution=path(catalog.SOLUTION),
        # The body rolled is the description's, for both of the paper's models too (its
        # rolling is generated from it).
        body=SYSTEM.file,
        system=SYSTEM_INPUT,
    output:
        table=path(catalog.ROLLED_MOTION),
        summary=path(catalog.ROLLED_SUMMARY),
    log:
        log("realization_E0={case}", "{tree}"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/realization.py"


rule realization_table:
    input:
        package=package_sources("realization_table.py"),
        summaries=paths(catalog.ROLLED_SUMMARY, tree=TREES, case=CASES),
    output:
        realization=report(
            path(catalog.REALIZATION),
            caption="../report/realization_table.rst",
            category="Realization by centrodes",
        ),
    log:
        log("realization_table"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/realization_table.py"


rule realization_figure:
    input:
        package=package_sources("realization_figure.py"),
        summaries=realization_inputs(catalog.ROLLED_SUMMARY),
        tables=realization_inputs(catalog.ROLLED_MOTION),
    output:
        pdf=path(catalog.REALIZATION_FIGURE, ext="pdf"),
        png=report(
            path(catalog.REALIZATION_FIGURE, ext="png"),
            caption="../report/realization.rst",
            category=paper_category("Realization by centrodes"),
        ),
    log:
        log("{figtree}/realization_figure"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/realization_figure.py"
