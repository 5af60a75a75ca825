# Parameter study: every energy of config["study"] at every mass rate k, one job per pair.
# Not part of rule all: run `snakemake study --configfile config/study.yaml` (locally or with
# `--workflow-profile workflow/profiles/slurm` on a cluster). The jobs are independent, so
# they fan out to as many cores or cluster nodes as are given.


rule study:
    input:
        final_output(["study"]),


rule study_solve:
    input:
        package=package_sources("study_solve.py"),
        code=path(catalog.DERIVED_CODE, tree=RESULTS),
    output:
        solution=path(catalog.STUDY_SOLUTION),
        trajectory=path(catalog.STUDY_TRAJECTORY),
    log:
        log("solve_k={k}_E0={case}", f"{RESULTS}/study"),
    wildcard_constraints:
        k=r"[0-9.e+-]+",
        case=r"[0-9.e+-]+",
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=MODEL,
        solver=SOLVER,
        trajectory_points=config["solver"]["trajectory_points"],
    script:
        "../scripts/study_solve.py"


# The summary only gathers the study's small solution files: on a cluster it runs where
# Snakemake runs, instead of waiting in the queue and on the executor's polling.
localrules:
    study_summary,


rule study_summary:
    input:
        package=package_sources("study_summary.py"),
        solutions=paths(catalog.STUDY_SOLUTION, k=PLAN.study_k, case=PLAN.study_cases),
    output:
        summary=path(catalog.STUDY_SUMMARY),
    log:
        log("study_summary", f"{RESULTS}/study"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/study_summary.py"
