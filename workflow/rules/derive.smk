rule derive:
    input:
        package=PACKAGE,
    output:
        code=f"{RESULTS}/derivation/reduced.py",
        doc=f"{RESULTS}/derivation/derivation.md",
    params:
        model=MODEL,
    log:
        f"{RESULTS}/logs/derive.log",
    script:
        "../scripts/derive.py"
