# Independent direct method (CasADi + IPOPT) for every case and both model variants, and its
# comparison with the indirect extremals. A separate target group: `snakemake -j2 direct`.
DIRECT_MODELS = sorted({MODEL, OTHER_MODEL})
DIRECT_COMPARISON = f"{RESULTS}/direct_vs_indirect.csv"
DIRECT_MESH = [
    f"{RESULTS}/direct/{model}/E0={case}_mesh.csv"
    for model in DIRECT_MODELS
    for case in CASES
]


DIRECT_RECORDS = [
    f"{RESULTS}/direct/{model}/E0={case}.json"
    for model in DIRECT_MODELS
    for case in CASES
]


rule direct_solve:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("direct_solve.py"),
    output:
        record=f"{RESULTS}/direct/{{variant}}/E0={{case}}.json",
        mesh=f"{RESULTS}/direct/{{variant}}/E0={{case}}_mesh.csv",
    log:
        f"{RESULTS}/logs/direct_{{variant}}_E0={{case}}.log",
    wildcard_constraints:
        variant="|".join(MODELS),
    conda:
        "../envs/replication.yaml"
    params:
        physical=config["params"],
        boundary=config["boundary"],
    script:
        "../scripts/direct_solve.py"


rule direct_compare:
    input:
        package=package_sources("direct_compare.py"),
        records=DIRECT_RECORDS,
        variants=VARIANTS,
        transversality=TRANSVERSALITY,
        codes=[CODE, VARIANT_CODE],
    output:
        comparison=report(
            DIRECT_COMPARISON,
            caption="../report/direct_vs_indirect.rst",
            category="Audit",
        ),
    log:
        f"{RESULTS}/logs/direct_compare.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/direct_compare.py"


rule direct:
    input:
        DIRECT_COMPARISON,
        DIRECT_MESH,
        f"{FIGURES}/REPLICATION.md",


# The report needs the direct comparison, so it belongs to this target group too.
REPORT_FIGURES = [f for f in PAPER_FIGURES if f.endswith(".png")]
REPORT_FIGURES += [SWEEP_FIGURE[1], REALIZATION_FIGURE[1]]
REPORT_CAPTIONS = [f"workflow/report/{Path(f).stem}.rst" for f in REPORT_FIGURES]
REPLICATION = f"{FIGURES}/REPLICATION.md"


rule replication_report:
    input:
        package=package_sources("replication_report.py"),
        table1_vs_paper=f"{RESULTS}/table1_vs_paper.csv",
        critical=f"{RESULTS}/critical_energy.json",
        critical_variant=f"{VARIANT}/critical_energy.json",
        variants=VARIANTS,
        transversality=TRANSVERSALITY,
        direct=DIRECT_COMPARISON,
        claims=CLAIMS,
        sweep=SWEEP,
        realization=REALIZATION,
        figures=REPORT_FIGURES,
        captions=REPORT_CAPTIONS,
    output:
        report=REPLICATION,
        numbers=f"{RESULTS}/replication_numbers.json",
    log:
        f"{RESULTS}/logs/replication_report.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/replication_report.py"


rule replication:
    input:
        REPLICATION,
