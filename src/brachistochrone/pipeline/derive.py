"""Rules of ``workflow/rules/derive.smk``: the automated derivation of each model."""

from __future__ import annotations

import importlib.metadata
import time
from pathlib import Path


def derive(*, model: str, code, doc, system=None) -> None:
    """Derive the reduced TPBVP of ``model``; write its generated code and its document.

    With ``system`` (a description: ``config/systems/paper.yaml`` for its derived variant
    ``consistent``), the state equations of its variant ``model`` are derived from the
    description by eqs. (3)-(17), named as its ``System`` solves them; without it, they are
    the typed-in ones of ``symbolic.model`` (``as_printed``: eq. 18 as printed, the one set of
    equations not derived).

    Where a C compiler works, also build the compiled integrator of the shooting around the
    generated model into the cache of the jobs (see :mod:`.jobs`), so that the jobs that shoot
    load it even where no compiler is (the nodes of a cluster).
    """
    from ..symbolic.compile import derived, derived_system

    start = time.perf_counter()
    if system:
        from ..core.description import load

        # The derived equations are named as the file names them (key derived; the paper's
        # are the model consistent of the default run), or by the system's name and -derived.
        source, document, cached, discarded = derived_system(load(system), model)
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


def derivation_facts(*, system, documents, solution, trajectory, facts) -> None:
    """What the derivation of the paper's disk shows about eqs. (4), (7), (17) and (37)
    (:mod:`brachistochrone.symbolic.facts`), with ``lambda3(t_f)`` of both models at the
    ``p(t_f)`` of the derived model's case ``solution`` (and its ``trajectory``, whose last
    ``lambda3`` the derived formula must give), checked against each model's derivation
    document among ``documents`` (the line of eq. 37 the facts state must be there)."""
    import dataclasses
    import math

    from ..core import catalog
    from ..core.description import PRINTED, load
    from ..symbolic import facts as f
    from ..symbolic.derivation import derive
    from ..symbolic.system import mechanics, state_equations

    record = catalog.SOLUTION.read(solution)
    values = {k: v for k, v in record["params"].items() if k != "model"}
    model = record["params"]["model"]
    desc = load(system)
    if not desc.is_derived(model):
        raise ValueError(
            f"{solution}: params.model = {model!r}; allowed: {desc.derived!r}, the derived model"
        )
    mech = mechanics(desc)
    derived = derive(dataclasses.replace(state_equations(desc, mech), name=model))
    by_model = {PRINTED: derive(PRINTED), model: derived}
    shown = {}
    for path in documents:
        text = catalog.DERIVATION.read(path)
        name = next((m for m in by_model if f"model `{m}`" in text.split("\n", 1)[0]), None)
        if name is None:
            raise ValueError(f"{path}: not the document of a model among {sorted(by_model)}")
        if f.document_line(by_model[name]) not in text:
            raise ValueError(f"{path}: its eq. (37) is not {f.lambda3_text(by_model[name])}")
        shown[name] = str(path)
    if set(shown) != set(by_model):
        raise ValueError(f"documents: one per model of {sorted(by_model)} needed, got {shown}")
    lam = catalog.TRAJECTORY.read(trajectory)
    if not math.isclose(lam["t"][-1], record["tf"], rel_tol=0, abs_tol=0):
        raise ValueError(f"{trajectory}: its last row is not t_f of {solution}")
    found = {
        "solution": str(solution),
        "trajectory": str(trajectory),
        "documents": shown,
        "case": record["case"],
        "E0": record["E0"],
        "p_final": record["p_final"],
        "R": values[f.RADIUS],
        "lambda3_solution": float(lam["lambda3"][-1]),
        "reduces_at_unit_R": f.reduces_at_unit_radius(derived, by_model[PRINTED]),
        **f.metric_facts(desc, mech),
    }
    for name, d in by_model.items():
        found[f"lambda3_final_{name}"] = f.lambda3_text(d)
        found[f"lambda3_at_case_{name}"] = f.lambda3_at(d, record["p_final"], values)
    catalog.DERIVATION_FACTS.write(facts, found)
    print(
        f"lambda3(t_f), eq. (37): derived {found[f'lambda3_final_{model}']}, printed "
        f"{found[f'lambda3_final_{PRINTED}']}; at p(t_f) of case {record['case']}: "
        f"{found[f'lambda3_at_case_{model}']:.6g} (the extremal ends at "
        f"{found['lambda3_solution']:.6g}) against {found[f'lambda3_at_case_{PRINTED}']:.6g}; "
        f"I_C / (M R^2) = {found['inertia_ratio']:g}; {found['metric_dq_nonzero']} of 27 "
        "d a_ij / d q^k are not zero"
    )
