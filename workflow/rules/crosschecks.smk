# Audit of the paper: the other model variant, transversality at t0, the energy sweep, and the
# generated replication report. Cheap rules: part of the default run.
VARIANTS = f"{RESULTS}/variants.csv"
TRANSVERSALITY = f"{RESULTS}/transversality.csv"
SWEEP = f"{RESULTS}/sweep_energy.csv"
SWEEP_FIGURE = [f"{FIGURES}/sweep_energy.{ext}" for ext in ("pdf", "png")]
AUDIT = [
    VARIANTS,
    TRANSVERSALITY,
    SWEEP,
    *SWEEP_FIGURE,
    f"{VARIANT}/critical_energy.json",
]


# Per-case files of both models, in config order.
SOLUTIONS = [f"{RESULTS}/cases/E0={c}/solution.json" for c in CASES]
TRAJECTORIES = [f"{RESULTS}/cases/E0={c}/trajectory.csv" for c in CASES]
VARIANT_SOLUTIONS = [f"{VARIANT}/cases/E0={c}/solution.json" for c in CASES]
VARIANT_TRAJECTORIES = [f"{VARIANT}/cases/E0={c}/trajectory.csv" for c in CASES]


INTERMEDIATE += [VARIANT_CODE, f"{VARIANT}/derivation/derivation.md"]
INTERMEDIATE += [*VARIANT_SOLUTIONS, *VARIANT_TRAJECTORIES]
# The sweep runs up to the critical energy, which is computed even if no case asks for it.
INTERMEDIATE += [f"{RESULTS}/critical_energy.json"]


rule variants:
    input:
        package=package_sources("variants.py"),
        solutions=SOLUTIONS,
        variant_solutions=VARIANT_SOLUTIONS,
    output:
        variants=report(VARIANTS, caption="../report/variants.rst", category="Audit"),
    log:
        f"{RESULTS}/logs/variants.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/variants.py"


rule transversality:
    input:
        package=package_sources("transversality.py"),
        codes=[CODE, VARIANT_CODE],
        solutions=[*SOLUTIONS, *VARIANT_SOLUTIONS],
        trajectories=[*TRAJECTORIES, *VARIANT_TRAJECTORIES],
    output:
        transversality=report(
            TRANSVERSALITY, caption="../report/transversality.rst", category="Audit"
        ),
    log:
        f"{RESULTS}/logs/transversality.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/transversality.py"


rule sweep:
    input:
        package=package_sources("sweep.py"),
        code=CODE,
        critical=f"{RESULTS}/critical_energy.json",
    output:
        sweep=SWEEP,
    log:
        f"{RESULTS}/logs/sweep.log",
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=MODEL,
        grid=config["sweep"],
        backend=config["solver"]["backend"],
    script:
        "../scripts/sweep.py"


rule sweep_figure:
    input:
        package=package_sources("sweep_figure.py"),
        table=SWEEP,
        solutions=SOLUTIONS,
    output:
        pdf=f"{FIGURES}/sweep_energy.pdf",
        png=report(
            f"{FIGURES}/sweep_energy.png",
            caption="../report/sweep_energy.rst",
            category="Audit",
        ),
    log:
        f"{RESULTS}/logs/sweep_figure.log",
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/sweep_figure.py"
