# The paper's title claim: the disk rolled on its own centrodes, driven by gravity and thrust
# only, for every case of both models; and the table of all of them.

REALIZATION_SUMMARIES = [
    f"{tree}/cases/E0={case}/realization.json" for tree in TREES for case in CASES
]
REALIZATION_TABLES = [p.replace(".json", ".csv") for p in REALIZATION_SUMMARIES]
REALIZATION = f"{RESULTS}/realization.csv"
REALIZATION_FIGURE = [f"{FIGURES}/realization.{ext}" for ext in ("pdf", "png")]
INTERMEDIATE += REALIZATION_SUMMARIES
INTERMEDIATE += REALIZATION_TABLES


rule realization:
    input:
        package=package_sources("realization.py"),
        code="{tree}/derivation/reduced.py",
        solution="{tree}/cases/E0={case}/solution.json",
    output:
        table="{tree}/cases/E0={case}/realization.csv",
        summary="{tree}/cases/E0={case}/realization.json",
    log:
        "{tree}/logs/realization_E0={case}.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/realization.py"


rule realization_table:
    input:
        package=package_sources("realization_table.py"),
        summaries=REALIZATION_SUMMARIES,
    output:
        realization=report(
            REALIZATION,
            caption="../report/realization_table.rst",
            category="Realization by centrodes",
        ),
    log:
        f"{RESULTS}/logs/realization_table.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/realization_table.py"


rule realization_figure:
    input:
        package=package_sources("realization_figure.py"),
        summaries=REALIZATION_SUMMARIES,
        tables=REALIZATION_TABLES,
    output:
        pdf=f"{FIGURES}/realization.pdf",
        png=report(
            f"{FIGURES}/realization.png",
            caption="../report/realization.rst",
            category="Realization by centrodes",
        ),
    log:
        f"{RESULTS}/logs/realization_figure.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/realization_figure.py"
