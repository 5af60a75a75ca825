# Per-case post-processing (tables behind Figures 2-6, Kelley verdict) and the paper's claims.


# The per-case outputs of rule analysis, for every configured case in config order.
SUMMARIES, REACTION_TABLES, KELLEY_TABLES = (
    [f"{RESULTS}/cases/E0={case}/{name}" for case in CASES]
    for name in ("summary.json", "reactions.csv", "kelley.csv")
)
CLAIMS = f"{RESULTS}/claims.csv"


rule analysis:
    input:
        package=package_sources("analysis.py"),
        code="{tree}/derivation/reduced.py",
        solution="{tree}/cases/E0={case}/solution.json",
    output:
        reactions="{tree}/cases/E0={case}/reactions.csv",
        kelley="{tree}/cases/E0={case}/kelley.csv",
        centrodes="{tree}/cases/E0={case}/centrodes.csv",
        summary="{tree}/cases/E0={case}/summary.json",
    log:
        "{tree}/logs/analysis_E0={case}.log",
    conda:
        "../envs/replication.yaml"
    params:
        grid=config["analysis"],
        backend=config["solver"]["backend"],
    script:
        "../scripts/analysis.py"


rule claims:
    input:
        package=package_sources("claims.py"),
        summaries=SUMMARIES,
        reactions=REACTION_TABLES,
        realizations=REALIZATION_SUMMARIES,
    output:
        claims=report(CLAIMS, caption="../report/claims.rst", category="Audit"),
    log:
        f"{RESULTS}/logs/claims.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/claims.py"
