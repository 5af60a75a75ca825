# Cross-checks of the paper's derivation: the other model variant, transversality at t0, the
# energy sweep and its figure, and the printed model set beside the consistent one. Cheap rules: part of the default run.


rule variants:
    input:
        package=package_sources("variants.py"),
        solutions=paths(catalog.SOLUTION, tree=[RESULTS], case=CASES),
        variant_solutions=paths(catalog.SOLUTION, tree=OTHER_TREES, case=CASES),
    output:
        variants=report(
            path(catalog.VARIANTS), caption="../report/variants.rst", category="Audit"
        ),
    log:
        log("variants"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/variants.py"


rule transversality:
    input:
        package=package_sources("transversality.py"),
        codes=paths(catalog.DERIVED_CODE, tree=TREES),
        solutions=paths(catalog.SOLUTION, tree=TREES, case=CASES),
        trajectories=paths(catalog.TRAJECTORY, tree=TREES, case=CASES),
        system=SYSTEM_INPUT,
    output:
        transversality=report(
            path(catalog.TRANSVERSALITY),
            caption="../report/transversality.rst",
            category="Audit",
        ),
    log:
        log("transversality"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/transversality.py"


rule sweep:
    input:
        package=package_sources("sweep.py"),
        code=path(catalog.DERIVED_CODE),
        critical=path(catalog.CRITICAL_ENERGY),
        system=SYSTEM_INPUT,
    output:
        sweep=report(
            path(catalog.SWEEP), caption="../report/sweep_table.rst", category="Audit"
        ),
    log:
        log("sweep", "{tree}"),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=model_of,
        grid=config["sweep"],
        solver=SOLVER,
    script:
        "../scripts/sweep.py"


rule sweep_figure:
    input:
        package=package_sources("sweep_figure.py"),
        table=path(catalog.SWEEP, tree=RESULTS),
        solutions=paths(catalog.SOLUTION, tree=[RESULTS], case=CASES),
    output:
        pdf=path(catalog.SWEEP_FIGURE, ext="pdf"),
        png=report(
            path(catalog.SWEEP_FIGURE, ext="png"),
            caption="../report/sweep_energy.rst",
            category="Audit",
        ),
    log:
        log("sweep_figure"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/sweep_figure.py"


rule printed_vs_corrected:
    input:
        package=package_sources("printed_vs_corrected.py"),
        sweeps=paths(catalog.SWEEP, tree=list(TREES)),
        criticals=paths(catalog.CRITICAL_ENERGY, tree=list(TREES)),
        solutions=[
            p
            for tree in TREES
            for p in paths(catalog.SOLUTION, tree=[tree], case=PLAN.paper_cases(tree))
        ],
    output:
        pdf=path(catalog.PRINTED_VS_CORRECTED, ext="pdf"),
        png=report(
            path(catalog.PRINTED_VS_CORRECTED, ext="png"),
            caption="../report/printed_vs_corrected.rst",
            category=f"The paper corrected ({SYSTEM.description.derived})",
        ),
    log:
        log("printed_vs_corrected"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/printed_vs_corrected.py"
