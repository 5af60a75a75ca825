"""Pipeline tasks: one module per workflow rule (or pair of rules sharing inputs).

Each task reads its declared inputs, makes its artifact and writes it; the scripts in
``workflow/scripts`` only pass their ``snakemake`` object's inputs, params and outputs here.
Each module imports only what its rule needs, so the package sources a rule depends on can be
read off its imports.
"""
