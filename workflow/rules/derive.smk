# The automated derivation of each model's singular-arc TPBVP (generated code and document).
# A local rule: on a cluster it runs where Snakemake runs (the login node, which has a C
# compiler), and builds the native integrator into the working directory for the nodes.


localrules:
    derive,


rule derive:
    input:
        package=package_sources("derive.py"),
        # The consistent model's equations are derived from the paper's system description
        # (eqs. 3-17); eq. (18) as printed is typed in (symbolic/model.py), so its tree has none.
        system=system_of,
    output:
        code=path(catalog.DERIVED_CODE),
        doc=path(catalog.DERIVATION),
    log:
        log("derive", "{tree}"),
    conda:
        "../envs/replication.yaml"
    params:
        model=model_of,
    script:
        "../scripts/derive.py"
