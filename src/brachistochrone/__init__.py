"""Brachistochronic motion of a variable-mass disk realized by centrodes: a replication.

The public entry point is :func:`solve`; see the README for the pipeline.

The public names are loaded on first access (PEP 562), not when the package is imported: a
workflow script importing one task module then imports only what that task needs, and the
package sources its rule depends on can be read off the imports (see :mod:`.pipeline.deps`).
"""

import importlib

__version__ = "0.1.0"

#: Public name -> submodule defining it.
_PUBLIC = {
    "Params": "core.params",
    "ParameterError": "core.params",
    "ShootingResult": "solving.result",
    "SolveError": "solving.result",
    "solve": "api",
}
__all__ = sorted(_PUBLIC)


def __getattr__(name: str):
    if name in _PUBLIC:
        return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
