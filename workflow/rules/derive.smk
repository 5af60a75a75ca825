rule derive:
    input:
        package=PACKAGE,
    output:
        code=f"{RESULTS}/derivation/reduced.py",
        doc=f"{RESULTS}/derivation/derivation.md",
    log:
        f"{RESULTS}/logs/derive.log",
    params:
        model=MODEL,
    script:
        "../scripts/derive.py"
