# Table 1 of each model's paper ({figtree}), and the printed one's cell-by-cell diff.


rule table1:
    input:
        package=package_sources("table1.py"),
        solutions=paper_inputs(catalog.SOLUTION),
    output:
        csv=report(
            path(catalog.TABLE1),
            caption="../report/table1.rst",
            category=paper_category("Table 1"),
        ),
        md=path(catalog.TABLE1_MD),
        tex=path(catalog.TABLE1_TEX),
    log:
        log("{figtree}/table1"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/table1.py"


rule compare_table1:
    input:
        package=package_sources("compare_table1.py"),
        solutions=paths(catalog.SOLUTION, tree=[RESULTS], case=CASES),
        paper=own(catalog.PAPER_TABLE1.pattern),
    output:
        comparison=report(
            path(catalog.TABLE1_VS_PAPER),
            caption="../report/table1_vs_paper.rst",
            category="Table 1",
        ),
    log:
        log("compare_table1"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/compare_table1.py"
