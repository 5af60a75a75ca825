# What the digits of Table 1 pin down: the sensitivities of every case of every model to the
# parameters of the run's system (by the implicit-function theorem on the shooting residual),
# and the parameters fitted to the printed table (Gauss-Newton with those sensitivities).


rule sensitivities:
    input:
        package=package_sources("sensitivities.py"),
        codes=paths(catalog.DERIVED_CODE, tree=TREES),
        solutions=PLAN.per_tree(catalog.SOLUTION, PLAN.realized),
        system=SYSTEM_INPUT,
    output:
        sensitivities=report(
            path(catalog.SENSITIVITIES),
            caption="../report/sensitivities.rst",
            category="Audit",
        ),
    log:
        log("sensitivities"),
    conda:
        "../envs/replication.yaml"
    params:
        # The parameters the rows name, with the description's units (the caption shows them).
        units=SYSTEM.sensitivity_units(),
    script:
        "../scripts/sensitivities.py"


rule parameter_fit:
    input:
        package=package_sources("parameter_fit.py"),
        code=path(catalog.DERIVED_CODE, tree=RESULTS),
        paper=own(catalog.PAPER_TABLE1.pattern),
    output:
        fit=report(
            path(catalog.PARAMETER_FIT),
            caption="../report/parameter_fit.rst",
            category="Audit",
        ),
        directions=report(
            path(catalog.PARAMETER_DIRECTIONS),
            caption="../report/parameter_directions.rst",
            category="Audit",
        ),
    log:
        log("parameter_fit"),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        model=MODEL,
        solver=SOLVER,
    script:
        "../scripts/parameter_fit.py"
