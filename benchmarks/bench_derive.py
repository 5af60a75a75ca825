"""Section ``derive``: deriving each system of ``config/systems/`` from its description.

Each repetition is a fresh process that imports sympy and the package first, then times
``symbolic.compile.derived_system`` (eqs. 3-17 from the description, then the singular-arc
TPBVP of eqs. 20-39 and the generated Python and C source) from an empty cache; compiling the
C source is not part of it. Issue 25's goals: at most 4 s for ``paper.yaml`` and 10 s for each
other system of the folder, on the machine of benchmarks/README.md.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from common import row, spread

SECTION = "derive"
SYSTEMS = Path(__file__).resolve().parents[1] / "config" / "systems"
#: What one repetition runs: its own wall time of the derivation alone, on stdout.
PROGRAM = """
import sys, time
import sympy  # imported before the clock starts, as in a job that derives
from brachistochrone.core.description import load
from brachistochrone.symbolic import compile as c
desc = load(sys.argv[1])
start = time.perf_counter()
found = c.derived_system(desc)
assert not found.cached
print(time.perf_counter() - start)
"""


def derive_once(path: Path, cache: Path) -> float:
    env = {"BRACHISTOCHRONE_CACHE": str(cache), "PATH": "/usr/bin:/bin"}
    out = subprocess.run(
        [sys.executable, "-c", PROGRAM, str(path)], env=env, check=True, capture_output=True
    )
    return float(out.stdout.decode().split()[-1])


def run(context) -> list[dict]:
    rows = []
    for path in sorted(SYSTEMS.glob("*.yaml")):
        runs = max(3, context.runs)
        times = [derive_once(path, context.tmp / f"derive-{path.stem}-{i}") for i in range(runs)]
        goal = 4.0 if path.stem == "paper" else 10.0
        rows.append(
            row(
                SECTION,
                "derive a system from its description (no C compilation)",
                path.name,
                runs,
                spread(times),
                detail=f"goal <= {goal:g} s",
            )
        )
    return rows
