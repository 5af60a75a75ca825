"""Rules of ``workflow/rules/derive.smk``: the automated derivation of each model."""

from __future__ import annotations

import time
from pathlib import Path


def derive(*, model: str, code, doc) -> None:
    """Derive the reduced TPBVP of ``model``; write its generated code and its document.

    Where a C compiler works, also build the compiled integrator of the shooting around the
    generated model into the cache of the jobs (see :mod:`.jobs`), so that the jobs that shoot
    load it even where no compiler is (the nodes of a cluster).
    """
    from ..symbolic.codegen import generate_source
    from ..symbolic.derivation import derive as derive_model
    from ..symbolic.document import markdown

    start = time.perf_counter()
    d = derive_model(model)
    derived = time.perf_counter()
    source = generate_source(d)
    Path(code).write_text(source)
    generated = time.perf_counter()
    Path(doc).write_text(markdown(d))
    print(
        f"model {model}: H^a, {{H^1, H^2}} = {d.bracket_12} (checked), v_a, lambda_a, b, K, "
        f"u = -K^-1 b, the costate equations and lambda3(t_f) derived by Poisson brackets in "
        f"{derived - start:.2f} s; code generated (common subexpressions eliminated, Python "
        f"and C) in {generated - derived:.2f} s; the document in "
        f"{time.perf_counter() - generated:.2f} s"
    )
    prebuild(source)


def prebuild(source: str) -> None:
    """Build (or find) the native integrator of generated ``source``; say where, or why not."""
    from ..numeric import native
    from ..numeric.compiled import from_source

    compiled = from_source(source)
    problem = native.available(compiled.scalar.C_MODEL)
    if problem is not None:
        print(f"native integrator not built here: no working C compiler ({problem})")
        return
    print(f"native integrator: {compiled.native.path}")
