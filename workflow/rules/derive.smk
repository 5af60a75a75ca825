rule derive:
    input:
        package=package_sources("derive.py"),
    output:
        code=f"{RESULTS}/derivation/reduced.py",
        doc=f"{RESULTS}/derivation/derivation.md",
    log:
        f"{RESULTS}/logs/derive.log",
    conda:
        "../envs/replication.yaml"
    params:
        model=MODEL,
    script:
        "../scripts/derive.py"
