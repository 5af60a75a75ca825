r"""Generate what the rolling of a described body on its centrodes needs, in Python and C.

The realization by centrodes (:mod:`brachistochrone.realization.realize`) rolls the system's
real body, whatever its description: its metric, its potential, its thrusts. The rolling
equation is therefore not written by hand for one body; its ingredients are derived from the
description by the same route as the state equations (:func:`.system.mechanics`, eqs. 3-17)
and generated as code:

at ``(t, q, p)`` (``q = (x_C, y_C, phi)``, ``p = q'``)

- the metric ``a_ij(q, t)`` of eq. (3) (six entries of the symmetric matrix),
- its **partial** time derivative ``d_t a_ij`` (at fixed ``q``, as eq. 7 writes it),
- its total derivative along the motion ``a_ij' = sum_k d_k a_ij p^k + d_t a_ij``,
- the active generalized forces ``F_i = -d_i Pi + Q^w_i + Q^var_i`` (gravity from the
  potential of eq. 5, the description's forces of eq. 6, the thrust and mass-change terms of
  eq. 10),
- their non-potential part ``N_i = Q^w_i + Q^var_i``, the potential ``Pi`` and ``d_t Pi``,
- the covariant forces ``c_i = F_i - (d_t a_ij) p^j - G_i,kr p^k p^r`` of
  :mod:`.system`, so that the generalized reaction of a constraint is the residual of
  Lagrange's equations, ``R = a q'' - c``;

and at ``q`` the fixed-frame positions of the description's points (the realization table's
point columns). The rolling mechanics built from these (the 1-DOF equation in the kinetic speed,
the reaction, the energy balance) are in :mod:`brachistochrone.realization.body_rolling` and
``numeric/rolling.c``.

Lagrange's equations ``a q'' + G(q', q') + (d_t a) q' = F + R`` with a reaction ``R`` that does
no work on the constraint give the energy-type identity

.. math:: \frac{dT}{dt} = q'\cdot F - \tfrac12\, q'^T (\partial_t a)\, q'

(the Christoffel part is ``1/2 q'^T (d_q a . q') q'``, which cancels the same part of
``dT/dt``); on a curve ``q = Q(sigma)`` that is the brief's ``Q_sigma sigma' - 1/2
(Q'^T d_t a Q') sigma'^2``.

The generated module is plain Python executed with :mod:`math` and :mod:`numpy`
(:mod:`brachistochrone.numeric.rolling_body`); it carries ``C_BODY``, the same function
``body_terms`` in C, which ``numeric/rolling.c`` includes after the model. It is cached on disk
as the state equations are (:mod:`.compile`), under a key of the description's bytes and the
sources that derive it (sympy is imported only to generate it).
"""

from __future__ import annotations

import json
from pathlib import Path

from ..core.description import SystemDescription
from ..core.system import safe_name
from ..numeric.native import cache_dir
from ..numeric.rolling_body import TERMS, CompiledBody, body_from_source
from .compile import _key, _sha256, _store, _system_sources

_INDEX = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def rolling_expressions(desc: SystemDescription) -> tuple[dict, list]:
    """``({name: expr} of TERMS, [(point name, x, y)])`` of the body of ``desc`` (see the
    module docstring), in the symbols of :func:`.system.mechanics`."""
    import sympy as sp  # only when generating: a job that loads a cached body needs no sympy

    from .system import mechanics

    m = mechanics(desc)
    q, p, t = m.q, m.p, m.t
    a, a_t = m.metric, m.metric_dt
    grad = [sp.diff(m.potential, qi) for qi in q]
    nonpotential = [m.q_w[i] + m.q_var[i] for i in range(3)]
    out = {}
    for tag, (i, j) in zip(("11", "12", "13", "22", "23", "33"), _INDEX, strict=True):
        out[f"a{tag}"] = a[i][j]
        out[f"at{tag}"] = a_t[i][j]
        out[f"ad{tag}"] = sum((sp.diff(a[i][j], q[k]) * p[k] for k in range(3)), a_t[i][j])
    for i in range(3):
        out[f"F{i + 1}"] = -grad[i] + nonpotential[i]
        out[f"N{i + 1}"] = nonpotential[i]
        out[f"c{i + 1}"] = m.covariant[i]
    out["Pi"] = m.potential
    out["Pi_t"] = sp.diff(m.potential, t)
    points = [(pt.name, *pt.position) for pt in m.points]
    return {name: out[name] for name in TERMS}, points


def generate_body_source(desc: SystemDescription) -> str:
    """The generated module of the rolling of ``desc``'s body (module docstring)."""
    from sympy.printing.c import C99CodePrinter

    from .codegen import _python, _stage

    exprs, points = rolling_expressions(desc)
    par_names = tuple(desc.equation_parameters())
    outputs = [f"_o_{n}" for n in TERMS]
    pairs = _stage(outputs, list(exprs.values()), "r")
    point_names = [f"_o_{c}_{name}" for name, _x, _y in points for c in ("x", "y")]
    point_pairs = _stage(point_names, [e for _n, x, y in points for e in (x, y)], "s")
    unpack = ["q1, q2, q3 = q", "p1, p2, p3 = p", "q4 = t"]  # q4: the time of .system
    unpack += [f"{', '.join(par_names)}, = par"] if par_names else []
    terms = ["def terms(t, q, p, par):"] + [f"    {s}" for s in unpack + _python(pairs)]
    terms.append(f"    return [{', '.join(outputs)}]")
    where = ["def points(q, par):"] + [f"    {s}" for s in unpack[:1] + unpack[3:]]
    where += [f"    {s}" for s in _python(point_pairs)]
    where.append(f"    return [{', '.join(point_names)}]")
    ccode = C99CodePrinter().doprint
    c = [
        f"/* Generated by brachistochrone.symbolic.rolling_code from the system {desc.name}. */",
        "/* Do not edit. */",
        f"#define BODY_NTERMS {len(TERMS)}",
        f"#define BODY_NPAR {len(par_names)}",
        "static void body_terms(double t, const double *q, const double *p, const double *par,",
        "                       double *out)",
        "{",
    ]
    body = [f"const double q{i + 1} = q[{i}];" for i in range(3)]
    body += [f"const double p{i + 1} = p[{i}];" for i in range(3)]
    body += ["const double q4 = t;"]
    body += [f"const double {n} = par[{i}];" for i, n in enumerate(par_names)]
    body += ["(void)q1; (void)q2; (void)q3; (void)q4; (void)p1; (void)p2; (void)p3;"]
    body += [f"const double {s} = {ccode(e)};" for s, e in pairs]
    body += [f"out[{i}] = {name};" for i, name in enumerate(outputs)]
    c += [f"    {line}" for line in body] + ["}"]
    header = (
        f'"""Generated by brachistochrone.symbolic.rolling_code from the system {desc.name}: '
        'the rolling of its body. Do not edit."""\n\n'
        f"NAME = {desc.name!r}\n"
        f"PARAMETERS = {par_names!r}\n"
        f"POINTS = {tuple(name for name, _x, _y in points)!r}\n"
    )
    c_text = "\n".join(c) + "\n"
    return "\n\n".join([header, "\n".join(terms) + "\n", "\n".join(where) + "\n",
                        f'C_BODY = r"""\n{c_text}"""\n'])  # fmt: skip


#: The source of this module enters the key of the cached body (with the sources of the
#: state equations' derivation, :func:`.compile._key`).
_SELF = Path(__file__)


def body_cache_entry(desc: SystemDescription) -> Path:
    """Where the cached generated rolling of ``desc``'s body lives (``.py`` and ``.sha256``)."""
    extra = ("rolling", desc.sha256, _SELF.read_text(), *_system_sources())
    name = f"body-{safe_name(desc)}"
    return cache_dir() / "models" / f"{name}-{_key(name, extra)}"


def body_source(desc: SystemDescription) -> str:
    """The generated rolling of ``desc``'s body: from the cache if a whole entry is there
    (its SHA-256 recorded and matching), else generated (about a second of sympy) and cached."""
    base = body_cache_entry(desc)
    py, record = base.with_suffix(".py"), base.with_suffix(".sha256")
    try:
        source = py.read_text()
        if json.loads(record.read_text()) == {"py": _sha256(source)}:
            compile(source, str(py), "exec")
            return source
    except (OSError, ValueError, SyntaxError):
        pass  # none, or damaged: generated anew below (and overwritten)
    source = generate_body_source(desc)
    _store(py, source)
    _store(record, json.dumps({"py": _sha256(source)}))  # last: a recorded entry is whole
    return source


#: Loaded bodies of this process, by the description's SHA-256.
_bodies: dict = {}


def compile_body(desc: SystemDescription) -> CompiledBody:
    """The generated rolling of the body of ``desc``, loaded (cached per process and on disk;
    the parameter values are not part of it, they are the runtime ``par``)."""
    if desc.sha256 not in _bodies:
        _bodies[desc.sha256] = body_from_source(body_source(desc))
    return _bodies[desc.sha256]
