"""Rules of ``workflow/rules/derive.smk``: the automated derivation of each model."""

from __future__ import annotations

import importlib.metadata
import time
from pathlib import Path


def derive(*, model: str, code, doc, system=None) -> None:
    """Derive the reduced TPBVP of ``model``; write its generated code and its document.

    With ``system`` (a description, ``config/systems/paper.yaml`` for the model
    ``consistent``), the state equations are derived from the description by eqs. (3)-(17)
    and named ``model`` (a system's variant ``derived``: named as its ``System`` solves it);
    without it, they are the typed-in ones of ``symbolic.model`` (``as_printed``: eq. 18 as
    printed, the one set of equations not derived).

    Where a C compiler works, also build the compiled integrator of the shooting around the
    generated model into the cache of the jobs (see :mod:`.jobs`), so that the jobs that shoot
    load it even where no compiler is (the nodes of a cluster).
    """
    from ..symbolic.compile import derived, derived_as, derived_system

    start = time.perf_counter()
    if system:
        from ..core.description import DERIVED, load

        desc = load(system)
        # A system's derived equations are named as its System solves them (its name and
        # -derived); the paper's are the model consistent of the default run.
        found = derived_system(desc) if model == DERIVED else derived_as(desc, model)
        source, document, cached, discarded = found
    else:
        source, document, cached, discarded = derived(model)
    if discarded:
        print(f"model {model}: {discarded}")
    Path(code).write_text(source)
    Path(doc).write_text(document)
    origin = f"state equations derived from {system} by eqs. (3)-(17); " if system else ""
    how = (
        "taken from the cache of an earlier derivation of the same sources (sympy "
        f"{importlib.metadata.version('sympy')})"
        if cached
        else origin + "derived by Poisson brackets: H^a, {H^1, H^2} = 0 (checked), v_a, "
        "lambda_a, b, K, u = -K^-1 b, the costate equations and lambda3(t_f); code generated "
        "with common subexpressions eliminated, in Python and C"
    )
    print(f"model {model}: {how}, in {time.perf_counter() - start:.2f} s")
    prebuild(source)


def prebuild(source: str) -> None:
    """Build (or find) the native integrator of generated ``source``; say where, or why not."""
    from ..numeric import native
    from ..numeric.compiled import from_source

    compiled = from_source(source)
    problem = native.available(compiled.scalar.C_MODEL)
    if problem is not None:
        print(f"native integrator not built here: the C compiler does not work ({problem})")
        return
    print(f"native integrator: {compiled.native.path}")
