"""The package's entry point for users: solve one case from Python, no workflow needed."""

from __future__ import annotations

from .core.defaults import DEFAULTS
from .core.params import Params, energy
from .core.solver_setting import SolverSetting
from .core.system import System
from .numeric.compiled import CompiledModel
from .solving.extremal import refusal, require_params, solve_tpbvp
from .solving.result import ShootingResult
from .solving.shooting import DEFAULT_BACKEND


def solve(
    E0: float,
    params: Params | System | None = None,
    *,
    guess=None,
    n_points: int = DEFAULTS["solver"]["trajectory_points"],
    compiled: CompiledModel | None = None,
    rtol: float = DEFAULTS["solver"]["rtol"],
    atol: float = DEFAULTS["solver"]["atol"],
    backend: str = DEFAULT_BACKEND,
) -> ShootingResult:
    """Solve the brachistochrone TPBVP for initial energy ``E0`` (see
    :func:`brachistochrone.solving.extremal.solve_tpbvp`, whose parameters these are;
    ``rtol``, ``atol`` and ``backend`` make its ``solver``,
    :class:`~brachistochrone.core.solver_setting.SolverSetting`).

    ``params`` defaults to the paper's (eq. 40, model ``as_printed``); a described system
    (:func:`brachistochrone.core.system.system`, a description file, its ``--set`` values and
    the variant of its equations) is solved the same way. Without ``compiled`` the model is
    derived in this process first (about 2 s of sympy, once per process; a system's
    derivation is cached on disk, :func:`~brachistochrone.symbolic.compile.compile_system`).
    A value that is not allowed (``E0`` not a positive finite number, or a ``Params`` value,
    checked when the ``Params`` is made) raises
    :class:`~brachistochrone.core.params.ParameterError`, a ``ValueError`` whose message names
    the key, the value and what is allowed. A parameter set
    with no motion at ``E0`` (a necessary physical condition fails,
    :mod:`brachistochrone.core.feasibility`, or the extremals end before ``E0``) returns a
    failed result with status 4 whose message names the parameter and the bound, before any
    model is derived where the configuration alone shows it. The dense trajectory (``t``,
    ``y``, ``sol``) is integrated when first read.

    Examples
    --------
    >>> from brachistochrone import solve
    >>> res = solve(10.0)
    >>> res.success, round(res.tf, 4)
    (True, 0.8721)
    """
    E0 = energy(E0)  # before the derivation of the model, which takes seconds
    params = Params() if params is None else params
    require_params(params)
    refused = refusal(E0, params)
    if refused is not None:
        return refused
    if compiled is None:
        from .symbolic.compile import compile_model, compile_system

        compiled = (
            compile_system(params) if isinstance(params, System) else compile_model(params.model)
        )
    return solve_tpbvp(
        E0,
        params,
        compiled,
        guess=guess,
        n_points=n_points,
        solver=SolverSetting(rtol=rtol, atol=atol, backend=backend),
    )
