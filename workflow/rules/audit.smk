# Audit of the paper: the other model variant, transversality at t0, the energy sweep, and the
# generated replication report. Cheap rules: part of the default run.
from brachistochrone.model import MODELS

# The variant not configured, solved at the same energies for the comparison (variants.csv).
OTHER_MODEL = [m for m in MODELS if m != MODEL][0]
VARIANT = f"{RESULTS}/variants/{OTHER_MODEL}"
VARIANT_CODE = f"{VARIANT}/derivation/reduced.py"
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


rule derive_variant:
    input:
        package=package_sources("derive.py"),
    output:
        code=VARIANT_CODE,
        doc=f"{VARIANT}/derivation/derivation.md",
    log:
        f"{RESULTS}/logs/variants/{OTHER_MODEL}/derive.log",
    conda:
        "../envs/replication.yaml"
    params:
        model=OTHER_MODEL,
    script:
        "../scripts/derive.py"


rule solve_variant:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("solve.py"),
        code=VARIANT_CODE,
    output:
        solution=f"{VARIANT}/cases/E0={{case}}/solution.json",
        trajectory=f"{VARIANT}/cases/E0={{case}}/trajectory.csv",
    log:
        f"{RESULTS}/logs/variants/{OTHER_MODEL}/solve_E0={{case}}.log",
    conda:
        "../envs/replication.yaml"
    params:
        model=OTHER_MODEL,
        physical=config["params"],
        boundary=config["boundary"],
        solver=config["solver"],
    script:
        "../scripts/solve.py"


rule critical_energy_variant:
    input:
        package=package_sources("critical_energy.py"),
        code=VARIANT_CODE,
    output:
        f"{VARIANT}/critical_energy.json",
    log:
        f"{RESULTS}/logs/variants/{OTHER_MODEL}/critical_energy.log",
    conda:
        "../envs/replication.yaml"
    params:
        model=OTHER_MODEL,
        physical=config["params"],
        boundary=config["boundary"],
        search=config["critical"],
    script:
        "../scripts/critical_energy.py"


rule variants:
    input:
        package=package_sources("variants.py"),
        solutions=SOLUTIONS,
        variant_solutions=VARIANT_SOLUTIONS,
    output:
        VARIANTS,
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
        TRANSVERSALITY,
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
        SWEEP,
    log:
        f"{RESULTS}/logs/sweep.log",
    conda:
        "../envs/replication.yaml"
    params:
        **MODEL_SETTINGS,
        grid=config["sweep"],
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
