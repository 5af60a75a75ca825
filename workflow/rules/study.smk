# Parameter study: every energy of config["study"] at every mass rate k, one job per pair.
# Not part of rule all: run `snakemake study --configfile config/study.yaml` (locally or with
# `--workflow-profile workflow/profiles/slurm` on a cluster). The jobs are independent, so
# they fan out to as many cores or cluster nodes as are given.
from brachistochrone.core.cases import case_key

STUDY = f"{RESULTS}/study"
STUDY_K = [case_key(k) for k in config["study"]["k"]]
STUDY_E = [case_key(e) for e in config["study"]["energies"]]


rule study:
    input:
        f"{STUDY}/summary.csv",


rule study_solve:
    input:
        package=package_sources("study_solve.py"),
        code=CODE,
    output:
        solution=f"{STUDY}/k={{k}}/E0={{case}}/solution.json",
        trajectory=f"{STUDY}/k={{k}}/E0={{case}}/trajectory.csv",
    log:
        f"{STUDY}/logs/solve_k={{k}}_E0={{case}}.log",
    wildcard_constraints:
        k=r"[0-9.e+-]+",
        case=r"[0-9.e+-]+",
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=MODEL,
        solver=config["solver"],
    script:
        "../scripts/study_solve.py"


rule study_summary:
    input:
        package=package_sources("study_summary.py"),
        solutions=expand(
            f"{STUDY}/k={{k}}/E0={{case}}/solution.json", k=STUDY_K, case=STUDY_E
        ),
    output:
        summary=f"{STUDY}/summary.csv",
    log:
        f"{STUDY}/logs/study_summary.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/study_summary.py"
