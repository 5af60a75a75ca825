# Figures 2-6 of the paper: each its own rule and script, drawn from the per-case tables only
# (Figure 6 from the cases of figures.centrode_energies, solved for it if not configured).


rule fig2_controls:
    input:
        package=package_sources("fig2_controls.py"),
        summaries=paths(catalog.CASE_SUMMARY, tree=[RESULTS], case=CASES),
        tables=paths(catalog.REACTIONS, tree=[RESULTS], case=CASES),
    output:
        pdf=path(catalog.FIG2, ext="pdf"),
        png=report(
            path(catalog.FIG2, ext="png"),
            caption="../report/fig2_controls.rst",
            category="Figures 2-6",
        ),
    log:
        log("fig2_controls"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig2_controls.py"


rule fig3_reactions:
    input:
        package=package_sources("fig3_reactions.py"),
        summaries=paths(catalog.CASE_SUMMARY, tree=[RESULTS], case=CASES),
        tables=paths(catalog.REACTIONS, tree=[RESULTS], case=CASES),
    output:
        pdf=path(catalog.FIG3, ext="pdf"),
        png=report(
            path(catalog.FIG3, ext="png"),
            caption="../report/fig3_reactions.rst",
            category="Figures 2-6",
        ),
    log:
        log("fig3_reactions"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig3_reactions.py"


rule fig4_friction:
    input:
        package=package_sources("fig4_friction.py"),
        summaries=paths(catalog.CASE_SUMMARY, tree=[RESULTS], case=CASES),
        tables=paths(catalog.REACTIONS, tree=[RESULTS], case=CASES),
    output:
        pdf=path(catalog.FIG4, ext="pdf"),
        png=report(
            path(catalog.FIG4, ext="png"),
            caption="../report/fig4_friction.rst",
            category="Figures 2-6",
        ),
    log:
        log("fig4_friction"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig4_friction.py"


rule fig5_kelley:
    input:
        package=package_sources("fig5_kelley.py"),
        summaries=paths(catalog.CASE_SUMMARY, tree=[RESULTS], case=CASES),
        tables=paths(catalog.KELLEY, tree=[RESULTS], case=CASES),
    output:
        pdf=path(catalog.FIG5, ext="pdf"),
        png=report(
            path(catalog.FIG5, ext="png"),
            caption="../report/fig5_kelley.rst",
            category="Figures 2-6",
        ),
    log:
        log("fig5_kelley"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/fig5_kelley.py"


rule fig6_centrodes:
    input:
        package=package_sources("fig6_centrodes.py"),
        summaries=paths(catalog.CASE_SUMMARY, tree=[RESULTS], case=CENTRODE_CASES),
        tables=paths(catalog.CENTRODES, tree=[RESULTS], case=CENTRODE_CASES),
    output:
        pdf=path(catalog.FIG6, ext="pdf"),
        png=report(
            path(catalog.FIG6, ext="png"),
            caption="../report/fig6_centrodes.rst",
            category="Figures 2-6",
        ),
    log:
        log("fig6_centrodes"),
    conda:
        "../envs/replication.yaml"
    params:
        R=config["params"]["R"],
    script:
        "../scripts/fig6_centrodes.py"
