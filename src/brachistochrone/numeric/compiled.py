"""Numeric model: the generated code of a derivation, loaded for scalar and vector use."""

from __future__ import annotations

import cmath
import functools
import inspect
import math
import types
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import numpy as np

from .native import NativeBuildError, NativeIntegrator


@dataclass(frozen=True)
class CompiledModel:
    """The generated functions of one model variant (see :mod:`.codegen`).

    ``scalar`` runs on Python floats, ``vector`` on numpy arrays, :attr:`native` is the
    compiled backward integrator of the shooting method and :attr:`sensitivity` the same with the
    parameters' directions (one library, built on first use); the compiled rolling of a body on
    the extremal's centrodes is the body's (:meth:`.rolling_body.CompiledBody.native`).
    """

    name: str
    source: str
    scalar: ModuleType
    vector: ModuleType

    def along(self, function: str, y, par) -> np.ndarray:
        """Evaluate vector function ``function`` on states ``y`` of shape ``(9, n)``.

        Constant outputs (such as ``q4' = 1``) are broadcast, so the result has shape
        ``(n_outputs, n)``.
        """
        fn = getattr(self.vector, function)
        args = (0.0, y, par) if function in ("rhs", "full_rhs") else (y, par)
        y = np.asarray(y, dtype=float)
        return np.array(np.broadcast_arrays(*fn(*args), y[0]))[:-1]

    @functools.cached_property
    def lambda3_takes_final_position(self) -> bool:
        """Whether the generated ``lambda3_final`` (eq. 37) takes the final position
        ``q1, q2, q3`` after ``par``: where the metric depends on ``q`` (the centre of mass off
        C), ``lambda3(t_f) = (a p)_3 / (p^T a p)`` does (see ``symbolic.codegen``)."""
        return len(inspect.signature(self.scalar.lambda3_final).parameters) == 8

    def lambda3_final_args(self, p1, p2, p3, tf, par, q_final) -> tuple:
        """The arguments of the generated ``lambda3_final`` and its gradients."""
        args = (p1, p2, p3, tf, par)
        return args + tuple(q_final) if self.lambda3_takes_final_position else args

    def lambda3_final_q_grad(self, p1, p2, p3, tf, par, q_final) -> tuple:
        """``d lambda3_final / d(q1, q2, q3)`` at the final position: the generated gradient
        where ``lambda3_final`` takes it (:attr:`lambda3_takes_final_position`), else zeros
        (it does not depend on it)."""
        if not self.lambda3_takes_final_position:
            return (0.0, 0.0, 0.0)
        grad = getattr(self.scalar, "lambda3_final_q_grad", None)
        if grad is None:
            raise NativeBuildError(
                f"generated code of model {self.name!r} has no lambda3_final_q_grad (written "
                "by an older version of the code generator); re-run the derive rule"
            )
        return tuple(grad(p1, p2, p3, tf, par, *q_final))

    @functools.cached_property
    def complex(self) -> ModuleType:
        """The generated functions on Python complex numbers (:mod:`cmath`), for complex steps
        ``Im f(x + i h v) / h = f'(x) v``: the generated code is arithmetic, integer powers and
        ``sin, cos, sqrt``, without ``abs`` or comparisons, so that is exact to round-off."""
        return _execute(self.source, f"{self.name}_cmath", cmath)

    @functools.cached_property
    def native(self) -> NativeIntegrator:
        """DOP853 with variational equations in C around ``C_MODEL`` (see :mod:`.native`)."""
        return NativeIntegrator(self._c_model())

    @functools.cached_property
    def sensitivity(self) -> NativeIntegrator:
        """The shooting with the parameters' directions in C (``sensitivity.c``, see
        :mod:`brachistochrone.solving.sensitivity`)."""
        return NativeIntegrator(self._c_model(), "sensitivity")

    def _c_model(self) -> str:
        """``C_MODEL`` of the generated code, if it is of this version of the native code."""
        model = getattr(self.scalar, "C_MODEL", None)
        if model is None or "#define MODEL_NSTATE" not in model:
            raise NativeBuildError(
                f"generated code of model {self.name!r} has no C_MODEL of this version of the "
                "native backend; re-run the derive rule"
            )
        return model


def load(source: str, name: str = "generated") -> tuple[ModuleType, ModuleType]:
    """Execute generated ``source`` twice: with :mod:`math` (scalar) and :mod:`numpy` (vector).

    The generated code uses only the bare names ``sin, cos, sqrt, pi`` and, for a described
    system, :data:`FUNCTIONS` and ``abs`` (see :mod:`.codegen`).
    Loading needs neither sympy nor scipy, so a job that only evaluates a model starts fast.

    Returns
    -------
    scalar, vector : module
        Two modules with the same functions; ``vector`` accepts arrays of shape ``(9, n)``.
    """
    return _execute(source, f"{name}_math", math), _execute(source, f"{name}_numpy", np)


#: The further functions a described system's generated code may call (``abs`` is Python's
#: own), supplied from the same library as ``sin, cos, sqrt``; numpy spells three otherwise.
FUNCTIONS = ("exp", "log", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh")
NUMPY_NAMES = {"asin": "arcsin", "acos": "arccos", "atan": "arctan"}


def _execute(source: str, name: str, lib) -> ModuleType:
    """The generated ``source`` run as module ``name`` with ``lib``'s ``sin, cos, sqrt`` (and
    :data:`FUNCTIONS`)."""
    module = types.ModuleType(name)
    module.__dict__.update(sin=lib.sin, cos=lib.cos, sqrt=lib.sqrt, pi=math.pi)
    spelled = NUMPY_NAMES if lib is np else {}
    module.__dict__.update({f: getattr(lib, spelled.get(f, f)) for f in FUNCTIONS})
    exec(compile(source, f"<{name}>", "exec"), module.__dict__)
    return module


def from_source(source: str) -> CompiledModel:
    """Load generated ``source``; its model name is read from its ``MODEL`` constant."""
    scalar, vector = load(source)
    return CompiledModel(scalar.MODEL, source, scalar, vector)


def load_model(path: str | Path) -> CompiledModel:
    """Load generated code written by the ``derive`` rule."""
    return from_source(Path(path).read_text())
