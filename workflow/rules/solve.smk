rule critical_energy:
    input:
        package=PACKAGE,
        code=CODE,
    output:
        f"{RESULTS}/critical_energy.json",
    params:
        **MODEL_SETTINGS,
        search=config["critical"],
    log:
        f"{RESULTS}/logs/critical_energy.log",
    script:
        "../scripts/critical_energy.py"


rule solve:
    input:
        unpack(solve_extra_inputs),
        package=PACKAGE,
        code=CODE,
    output:
        solution=f"{RESULTS}/cases/E0={{case}}/solution.json",
        trajectory=f"{RESULTS}/cases/E0={{case}}/trajectory.csv",
    params:
        **MODEL_SETTINGS,
        solver=config["solver"],
    log:
        f"{RESULTS}/logs/solve_E0={{case}}.log",
    script:
        "../scripts/solve.py"
