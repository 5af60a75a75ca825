# The critical energy and one solved case per energy, for either model's tree.


rule critical_energy:
    input:
        package=package_sources("critical_energy.py"),
        code="{tree}/derivation/reduced.py",
    output:
        critical="{tree}/critical_energy.json",
    log:
        "{tree}/logs/critical_energy.log",
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=model_of,
        search=config["critical"],
        backend=config["solver"]["backend"],
    script:
        "../scripts/critical_energy.py"


rule solve:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("solve.py"),
        code="{tree}/derivation/reduced.py",
    output:
        solution="{tree}/cases/E0={case}/solution.json",
        trajectory="{tree}/cases/E0={case}/trajectory.csv",
    log:
        "{tree}/logs/solve_E0={case}.log",
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=model_of,
        solver=config["solver"],
    script:
        "../scripts/solve.py"
