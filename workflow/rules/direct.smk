# Independent direct method (CasADi + IPOPT) for every case and every model of the run's system
# (the paper's two, or a system's variants), its comparison with the indirect extremals and its
# multistart: a separate target group, `snakemake -j2 direct` (the optional extra casadi); the
# replication report (reports.smk) holds it once it is made.


rule direct:
    input:
        final_output(["direct"]),


rule direct_solve:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("direct_solve.py"),
        system=SYSTEM_INPUT,
    output:
        record=path(catalog.DIRECT_RECORD),
        mesh=path(catalog.DIRECT_MESH),
    log:
        log("direct_{variant}_E0={case}"),
    wildcard_constraints:
        variant="|".join(SYSTEM.models),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
    script:
        "../scripts/direct_solve.py"


rule direct_compare:
    input:
        package=package_sources("direct_compare.py"),
        records=paths(catalog.DIRECT_RECORD, variant=PLAN.direct_models, case=CASES),
        extremals=direct_extremals(),
        transversality=path(catalog.TRANSVERSALITY),
        codes=paths(catalog.DERIVED_CODE, tree=TREES),
        system=SYSTEM_INPUT,
    output:
        comparison=report(
            path(catalog.DIRECT_COMPARISON),
            caption="../report/direct_vs_indirect.rst",
            category="Audit",
        ),
    log:
        log("direct_compare"),
    conda:
        "../envs/replication.yaml"
    params:
        solver=SOLVER,
    script:
        "../scripts/direct_compare.py"


# The multistart (audit.multistart): each case of each model solved again from random starts,
# config["direct"]["multistart"]["chunk"] of them per job, on the mesh of the case's direct
# solve; the verdicts gather the chunks.
rule direct_multistart:
    input:
        package=package_sources("direct_multistart.py"),
        record=path(catalog.DIRECT_RECORD),
        trajectory=extremal_trajectory,
        system=SYSTEM_INPUT,
    output:
        table=path(catalog.DIRECT_MULTISTART_CHUNK),
    log:
        log("direct_multistart_{variant}_E0={case}_chunk_{chunk}"),
    wildcard_constraints:
        variant="|".join(SYSTEM.models),
        chunk=r"[0-9]+",
    conda:
        "../envs/replication.yaml"
    params:
        multistart=MULTISTART,
    script:
        "../scripts/direct_multistart.py"


rule direct_multistart_verdicts:
    input:
        package=package_sources("direct_multistart_verdicts.py"),
        chunks=PLAN.multistart_chunks(),
        extremals=direct_extremals(),
        codes=paths(catalog.DERIVED_CODE, tree=TREES),
        system=SYSTEM_INPUT,
    output:
        multistart_table=report(
            path(catalog.DIRECT_MULTISTART),
            caption="../report/direct_multistart.rst",
            category="Audit",
        ),
        verdicts=report(
            path(catalog.DIRECT_MULTISTART_VERDICTS),
            caption="../report/direct_multistart_verdicts.rst",
            category="Audit",
        ),
    log:
        log("direct_multistart_verdicts"),
    conda:
        "../envs/replication.yaml"
    params:
        solver=SOLVER,
    script:
        "../scripts/direct_multistart_verdicts.py"


# The printed model's minimum time under bounded controls (audit.bounded_control), one job per
# case of config["direct"]["bounded_control"] solving every bound; the table gathers them.
rule direct_bounded:
    input:
        package=package_sources("direct_bounded.py"),
        solution=printed_solution,
        code=code_of(PRINTED),
    output:
        table=path(catalog.DIRECT_BOUNDED_CASE),
    log:
        log("direct_bounded_E0={case}"),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        bounded=BOUNDED,
        solver=SOLVER,
    script:
        "../scripts/direct_bounded.py"


rule direct_bounded_table:
    input:
        package=package_sources("direct_bounded_table.py"),
        cases=paths(catalog.DIRECT_BOUNDED_CASE, case=PLAN.bounded_cases),
    output:
        table=report(
            path(catalog.DIRECT_BOUNDED),
            caption="../report/direct_bounded_control.rst",
            category="Audit",
        ),
    log:
        log("direct_bounded_table"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/direct_bounded_table.py"
