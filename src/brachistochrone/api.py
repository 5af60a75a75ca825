"""The package's entry point for users: solve one case from Python, no workflow needed."""

from __future__ import annotations

from .core import tolerances as tol
from .core.params import Params
from .numeric.compiled import CompiledModel
from .solving.result import ShootingResult
from .solving.shooting import DEFAULT_BACKEND
from .solving.solve import solve as _solve


def solve(
    E0: float,
    params: Params | None = None,
    *,
    guess=None,
    n_points: int = 2001,
    compiled: CompiledModel | None = None,
    rtol: float = tol.RTOL,
    atol: float = tol.ATOL,
    backend: str = DEFAULT_BACKEND,
) -> ShootingResult:
    """Solve the brachistochrone TPBVP for initial energy ``E0`` (see
    :func:`brachistochrone.solving.solve.solve`, whose parameters these are).

    ``params`` defaults to the paper's (eq. 40, model ``as_printed``); without ``compiled`` the
    model is derived in this process first (about 2 s of sympy, once per process).

    Examples
    --------
    >>> from brachistochrone import solve
    >>> res = solve(10.0)
    >>> res.success, round(res.tf, 4)
    (True, 0.8721)
    """
    params = params or Params()
    if compiled is None:
        from .symbolic.compile import compile_model

        compiled = compile_model(params.model)
    return _solve(
        E0,
        params,
        compiled,
        guess=guess,
        n_points=n_points,
        rtol=rtol,
        atol=atol,
        backend=backend,
    )
