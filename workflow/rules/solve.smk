rule critical_energy:
    input:
        package=PACKAGE,
        code=CODE,
    output:
        f"{RESULTS}/critical_energy.json",
    log:
        f"{RESULTS}/logs/critical_energy.log",
    params:
        **MODEL_SETTINGS,
        search=config["critical"],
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
    log:
        f"{RESULTS}/logs/solve_E0={{case}}.log",
    params:
        **MODEL_SETTINGS,
        solver=config["solver"],
    script:
        "../scripts/solve.py"
