# Maps over the design parameters (config["maps"]), the run's system's by name (a system of
# the user's: only the maps it configures): each map's grid is cut into chunks, one
# job per chunk and model solving its points by continuation; the chunks of a map make its
# table and its figure. Each curve of the critical energy along one parameter is one job (all
# its models), continued on the augmented system, and its figure. Not part of rule all: run `snakemake maps -j2` (the default map,
# about a minute), or the large one of config/maps.yaml on a cluster
# (`--configfile config/maps.yaml --workflow-profile workflow/profiles/slurm`). A chunk is an
# artifact with its record: a damaged or missing chunk is solved again alone.


wildcard_constraints:
    map="|".join(re.escape(name) for name in MAPS) or "(?!)",
    curve="|".join(re.escape(name) for name in CURVES) or "(?!)",
    chunk=r"[0-9]+",


# The table and the figures only gather a map's chunks (a curve's table): on a cluster they
# run where Snakemake runs, instead of waiting in the queue and on the executor's polling.
localrules:
    map_table,
    map_figure,
    map_curve_figure,


# With the run's provenance: the config and the solver setting the maps were made with.
rule maps:
    input:
        final_output(["maps"]),
        path(catalog.PROVENANCE),


rule map_chunk:
    input:
        package=package_sources("map_chunk.py"),
        code=map_code,
        system=SYSTEM_INPUT,
    output:
        rows=path(catalog.MAP_CHUNK),
    log:
        log("map_{map}_{model}_chunk_{chunk}", f"{RESULTS}/maps"),
    wildcard_constraints:
        model="|".join(SYSTEM.models),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        spec=lambda wildcards: MAPS[wildcards.map],
        search=config["critical"],
        chunk_points=config["maps"]["chunk_points"],
        solver=SOLVER,
    script:
        "../scripts/map_chunk.py"


rule map_table:
    input:
        package=package_sources("map_table.py"),
        chunks=lambda wildcards: PLAN.map_chunks(wildcards.map),
    output:
        table=path(catalog.MAP_TABLE),
    log:
        log("map_{map}", f"{RESULTS}/maps"),
    conda:
        "../envs/replication.yaml"
    params:
        spec=lambda wildcards: MAPS[wildcards.map],
    script:
        "../scripts/map_table.py"


rule map_figure:
    input:
        package=package_sources("map_figure.py"),
        table=path(catalog.MAP_TABLE),
    output:
        pdf=path(catalog.MAP_FIGURE, ext="pdf"),
        png=report(
            path(catalog.MAP_FIGURE, ext="png"),
            caption="../report/map.rst",
            category="Maps",
        ),
    log:
        log("map_figure_{map}", f"{RESULTS}/maps"),
    conda:
        "../envs/replication.yaml"
    params:
        spec=lambda wildcards: MAPS[wildcards.map],
        # The run's point and the axes' units, the system's (the paper's in its run).
        marked=SYSTEM.parameter_values(),
        units=SYSTEM.parameter_units(),
        paper=SYSTEM.paper,
    script:
        "../scripts/map_figure.py"


rule map_curve:
    input:
        package=package_sources("map_curve.py"),
        codes=curve_codes,
        system=SYSTEM_INPUT,
    output:
        table=path(catalog.MAP_CURVE),
    log:
        log("curve_{curve}", f"{RESULTS}/maps"),
    conda:
        "../envs/replication.yaml"
    params:
        **PHYSICS,
        spec=lambda wildcards: CURVES[wildcards.curve],
        search=config["critical"],
        solver=SOLVER,
    script:
        "../scripts/map_curve.py"


rule map_curve_figure:
    input:
        package=package_sources("map_curve_figure.py"),
        table=path(catalog.MAP_CURVE),
    output:
        pdf=path(catalog.MAP_CURVE_FIGURE, ext="pdf"),
        png=report(
            path(catalog.MAP_CURVE_FIGURE, ext="png"),
            caption="../report/map_curve.rst",
            category="Maps",
        ),
    log:
        log("curve_figure_{curve}", f"{RESULTS}/maps"),
    conda:
        "../envs/replication.yaml"
    params:
        spec=lambda wildcards: CURVES[wildcards.curve],
        marked=SYSTEM.parameter_values(),
        units=SYSTEM.parameter_units(),
    script:
        "../scripts/map_curve_figure.py"
