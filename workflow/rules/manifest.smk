# Provenance record and SHA-256 manifest of every artifact.
from brachistochrone.reporting.provenance import record as provenance_record


rule provenance:
    input:
        package=package_sources("provenance.py"),
        code=path(catalog.DERIVED_CODE, tree=RESULTS),
    output:
        provenance=path(catalog.PROVENANCE),
    log:
        log("provenance"),
    conda:
        "../envs/replication.yaml"
    params:
        # Made at parse time: a new commit, version or config re-runs this rule.
        record=provenance_record(config, HOME, SYSTEM.record()),
        solver=SOLVER,
    script:
        "../scripts/provenance.py"


rule manifest:
    input:
        package=package_sources("manifest.py"),
        artifacts=manifest_artifacts,
    output:
        manifest=MANIFEST,
    log:
        log("manifest"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/manifest.py"
