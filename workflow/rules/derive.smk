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


# What the derivation of the paper's disk shows about eqs. (4), (7), (17) and (37), for the
# erratum: lambda3(t_f) of both models at p(t_f) of the first case of the derived model (its
# tree DERIVED_TREE, common.smk).


rule derivation_facts:
    input:
        package=package_sources("derivation_facts.py"),
        system=SYSTEM.file,
        documents=paths(catalog.DERIVATION, tree=TREES),
        solution=path(catalog.SOLUTION, tree=DERIVED_TREE, case=CASES[0]),
        trajectory=path(catalog.TRAJECTORY, tree=DERIVED_TREE, case=CASES[0]),
    output:
        facts=path(catalog.DERIVATION_FACTS),
    log:
        log("derivation_facts"),
    conda:
        "../envs/replication.yaml"
    script:
        "../scripts/derivation_facts.py"
