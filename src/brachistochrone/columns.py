"""Reading back the stored tables and sidecars, with no dependency beyond numpy.

The figure and claims rules read only what rule ``analysis`` wrote; keeping the readers here
(rather than in :mod:`.results_io`, which imports the solver) keeps those rules independent
of the solver's sources.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np


def read_columns(path) -> dict:
    """A CSV with a header line (as written by ``results_io.write_table``): name -> array.

    ``inf`` cells (an unbounded friction coefficient) are read as ``numpy.inf``.
    """
    with open(path) as handle:
        names = handle.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(names, data.T, strict=True))


def read_json(path) -> dict:
    return json.loads(Path(path).read_text())
