"""Brachistochronic motion of a variable-mass disk realized by centrodes: a replication.

The public entry point is :func:`solve`; see the README for the pipeline.
"""

from .params import Params
from .shooting import ShootingResult, SolveError, solve

__all__ = ["Params", "ShootingResult", "SolveError", "solve"]
__version__ = "0.1.0"
