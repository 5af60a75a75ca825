# Figures 2-6 of the paper: each its own rule and script, drawn from the per-case tables only.
from brachistochrone.core.cases import case_key

# The cases of Figure 6. One that is not among `energies` is solved for the figure alone
# (rules solve and analysis take any case key), so a configuration for Table 1 with other
# energies stays valid.
CENTRODE_CASES = [case_key(e) for e in config["figures"]["centrode_energies"]]

# Every case the figures analyse; their per-case tables (and the extra Figure 6 solutions)
# are intermediate artifacts that results/MANIFEST.sha256 must cover.
ANALYSED_CASES = list(dict.fromkeys(CASES + CENTRODE_CASES))
INTERMEDIATE += [
    f"{RESULTS}/cases/E0={case}/{name}"
    for case in ANALYSED_CASES
    for name in ("reactions.csv", "kelley.csv", "centrodes.csv", "summary.json")
]
INTERMEDIATE += [
    f"{RESULTS}/cases/E0={case}/{name}"
    for case in CENTRODE_CASES
    if case not in CASES
    for name in ("solution.json", "trajectory.csv")
]

PAPER_FIGURES = [
    f"{FIGURES}/{name}.{ext}"
    for name in (
        "fig2_controls",
        "fig3_reactions",
        "fig4_friction",
        "fig5_kelley",
        "fig6_centrodes",
    )
    for ext in ("pdf", "png")
]


rule fig2_controls:
    input:
        package=package_sources("fig2_controls.py"),
        summaries=SUMMARIES,
        tables=REACTION_TABLES,
    output:
        pdf=f"{FIGURES}/fig2_controls.pdf",
        png=report(
            f"{FIGURES}/fig2_controls.png",
            caption="../report/fig2_controls.rst",
            category="Figures 2-6",
        ),
    log:
        f"{RESULTS}/logs/fig2_controls.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig2_controls.py"


rule fig3_reactions:
    input:
        package=package_sources("fig3_reactions.py"),
        summaries=SUMMARIES,
        tables=REACTION_TABLES,
    output:
        pdf=f"{FIGURES}/fig3_reactions.pdf",
        png=report(
            f"{FIGURES}/fig3_reactions.png",
            caption="../report/fig3_reactions.rst",
            category="Figures 2-6",
        ),
    log:
        f"{RESULTS}/logs/fig3_reactions.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig3_reactions.py"


rule fig4_friction:
    input:
        package=package_sources("fig4_friction.py"),
        summaries=SUMMARIES,
        tables=REACTION_TABLES,
    output:
        pdf=f"{FIGURES}/fig4_friction.pdf",
        png=report(
            f"{FIGURES}/fig4_friction.png",
            caption="../report/fig4_friction.rst",
            category="Figures 2-6",
        ),
    log:
        f"{RESULTS}/logs/fig4_friction.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig4_friction.py"


rule fig5_kelley:
    input:
        package=package_sources("fig5_kelley.py"),
        summaries=SUMMARIES,
        tables=KELLEY_TABLES,
    output:
        pdf=f"{FIGURES}/fig5_kelley.pdf",
        png=report(
            f"{FIGURES}/fig5_kelley.png",
            caption="../report/fig5_kelley.rst",
            category="Figures 2-6",
        ),
    log:
        f"{RESULTS}/logs/fig5_kelley.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig5_kelley.py"


rule fig6_centrodes:
    input:
        package=package_sources("fig6_centrodes.py"),
        summaries=[f"{RESULTS}/cases/E0={c}/summary.json" for c in CENTRODE_CASES],
        tables=[f"{RESULTS}/cases/E0={c}/centrodes.csv" for c in CENTRODE_CASES],
    output:
        pdf=f"{FIGURES}/fig6_centrodes.pdf",
        png=report(
            f"{FIGURES}/fig6_centrodes.png",
            caption="../report/fig6_centrodes.rst",
            category="Figures 2-6",
        ),
    log:
        f"{RESULTS}/logs/fig6_centrodes.log",
    conda:
        "../envs/replication.yaml"
    params:
        R=config["params"]["R"],
    script:
        "../scripts/fig6_centrodes.py"
