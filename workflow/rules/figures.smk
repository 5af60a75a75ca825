# Figures 2-6 of each model's paper, in its figure folder ({figtree}: the configured model's,
# and the other model's corrected paper): each its own rule and script, drawn from the per-case
# tables only (Figure 6 from the cases of figures.centrode_energies, solved for it if needed).


rule fig2_controls:
    input:
        package=package_sources("fig2_controls.py"),
        summaries=paper_inputs(catalog.CASE_SUMMARY),
        tables=paper_inputs(catalog.REACTIONS),
    output:
        pdf=path(catalog.FIG2, ext="pdf"),
        png=report(
            path(catalog.FIG2, ext="png"),
            caption="../report/fig2_controls.rst",
            category=paper_category("Figures 2-6"),
        ),
    log:
        log("{figtree}/fig2_controls"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig2_controls.py"


rule fig3_reactions:
    input:
        package=package_sources("fig3_reactions.py"),
        summaries=paper_inputs(catalog.CASE_SUMMARY),
        tables=paper_inputs(catalog.REACTIONS),
    output:
        pdf=path(catalog.FIG3, ext="pdf"),
        png=report(
            path(catalog.FIG3, ext="png"),
            caption="../report/fig3_reactions.rst",
            category=paper_category("Figures 2-6"),
        ),
    log:
        log("{figtree}/fig3_reactions"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig3_reactions.py"


rule fig4_friction:
    input:
        package=package_sources("fig4_friction.py"),
        summaries=paper_inputs(catalog.CASE_SUMMARY),
        tables=paper_inputs(catalog.REACTIONS),
    output:
        pdf=path(catalog.FIG4, ext="pdf"),
        png=report(
            path(catalog.FIG4, ext="png"),
            caption="../report/fig4_friction.rst",
            category=paper_category("Figures 2-6"),
        ),
    log:
        log("{figtree}/fig4_friction"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig4_friction.py"


rule fig5_kelley:
    input:
        package=package_sources("fig5_kelley.py"),
        summaries=paper_inputs(catalog.CASE_SUMMARY),
        tables=paper_inputs(catalog.KELLEY),
    output:
        pdf=path(catalog.FIG5, ext="pdf"),
        png=report(
            path(catalog.FIG5, ext="png"),
            caption="../report/fig5_kelley.rst",
            category=paper_category("Figures 2-6"),
        ),
    log:
        log("{figtree}/fig5_kelley"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig5_kelley.py"


rule fig6_centrodes:
    input:
        package=package_sources("fig6_centrodes.py"),
        summaries=paper_inputs(catalog.CASE_SUMMARY, cases="centrodes"),
        tables=paper_inputs(catalog.CENTRODES, cases="centrodes"),
    output:
        pdf=path(catalog.FIG6, ext="pdf"),
        png=report(
            path(catalog.FIG6, ext="png"),
            caption="../report/fig6_centrodes.rst",
            category=paper_category("Figures 2-6"),
        ),
    log:
        log("{figtree}/fig6_centrodes"),
    conda:
        "../envs/replication.yaml"
    params:
        points=SYSTEM.points(),
    script:
        "../scripts/fig6_centrodes.py"
