# Per-case post-processing (tables behind Figures 2-6, Kelley verdict) and the paper's claims.


rule analysis:
    input:
        package=package_sources("analysis.py"),
        code=path(catalog.DERIVED_CODE),
        solution=path(catalog.SOLUTION),
        system=SYSTEM_INPUT,
    output:
        reactions=path(catalog.REACTIONS),
        kelley=path(catalog.KELLEY),
        centrodes=path(catalog.CENTRODES),
        summary=path(catalog.CASE_SUMMARY),
    log:
        log("analysis_E0={case}", "{tree}"),
    conda:
        "../envs/replication.yaml"
    params:
        grid=config["analysis"],
        # The body's points whose paths the centrodes' table holds (the paper's A and B).
        points=SYSTEM.points(),
    script:
        "../scripts/analysis.py"


rule claims:
    input:
        package=package_sources("claims.py"),
        summaries=paths(catalog.CASE_SUMMARY, tree=[RESULTS], case=CASES),
        reactions=paths(catalog.REACTIONS, tree=[RESULTS], case=CASES),
        realizations=paths(catalog.ROLLED_SUMMARY, tree=TREES, case=CASES),
    output:
        claims=report(
            path(catalog.CLAIMS), caption="../report/claims.rst", category="Audit"
        ),
    log:
        log("claims"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/claims.py"
