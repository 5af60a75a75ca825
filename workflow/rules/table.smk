# Table 1 and its cell-by-cell diff against the printed one.


rule table1:
    input:
        package=package_sources("table1.py"),
        solutions=[solution(c) for c in CASES],
    output:
        csv=report(
            f"{FIGURES}/table1.csv",
            caption="../report/table1.rst",
            category="Table 1",
        ),
        md=f"{FIGURES}/table1.md",
        tex=f"{FIGURES}/table1.tex",
    log:
        f"{RESULTS}/logs/table1.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/table1.py"


rule compare_table1:
    input:
        package=package_sources("compare_table1.py"),
        solutions=[solution(c) for c in CASES],
        paper="config/paper/table1.csv",
    output:
        comparison=report(
            f"{RESULTS}/table1_vs_paper.csv",
            caption="../report/table1_vs_paper.rst",
            category="Table 1",
        ),
    log:
        f"{RESULTS}/logs/compare_table1.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/compare_table1.py"
