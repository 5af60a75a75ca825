rule critical_energy:
    input:
        package=package_sources("critical_energy.py"),
        code=CODE,
    output:
        f"{RESULTS}/critical_energy.json",
    log:
        f"{RESULTS}/logs/critical_energy.log",
    conda:
        "../envs/replication.yaml"
    params:
        **MODEL_SETTINGS,
        search=config["critical"],
    script:
        "../scripts/critical_energy.py"


rule solve:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("solve.py"),
        code=CODE,
    output:
        solution=f"{RESULTS}/cases/E0={{case}}/solution.json",
        trajectory=f"{RESULTS}/cases/E0={{case}}/trajectory.csv",
    log:
        f"{RESULTS}/logs/solve_E0={{case}}.log",
    conda:
        "../envs/replication.yaml"
    params:
        **MODEL_SETTINGS,
        solver=config["solver"],
    script:
        "../scripts/solve.py"
