# The critical energy and one solved case per energy, for either model's tree.


rule critical_energy:
    input:
        package=package_sources("critical_energy.py"),
        code=path(catalog.DERIVED_CODE),
        system=SYSTEM_INPUT,
    output:
        critical=path(catalog.CRITICAL_ENERGY),
    log:
        log("critical_energy", "{tree}"),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=model_of,
        search=config["critical"],
        solver=SOLVER,
        named=SYSTEM.record(),
    script:
        "../scripts/critical_energy.py"


rule solve:
    input:
        unpack(solve_extra_inputs),
        package=package_sources("solve.py"),
        code=path(catalog.DERIVED_CODE),
        system=SYSTEM_INPUT,
    output:
        solution=path(catalog.SOLUTION),
        trajectory=path(catalog.TRAJECTORY),
    log:
        log("solve_E0={case}", "{tree}"),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=model_of,
        solver=SOLVER,
        trajectory_points=config["solver"]["trajectory_points"],
        # The system every record names (the paper's: paper.yaml at the run's values).
        named=SYSTEM.record(),
    script:
        "../scripts/solve.py"
