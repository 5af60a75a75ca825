"""The import contract of the package: each layer imports only the layers below it, and the
heavy libraries only where they are needed.

Read off every import statement of every module (also those inside functions), so that a lazy
import cannot hide an import against the direction. The parse of the workflow and a solve job
are checked at run time too: neither may load sympy or matplotlib, nor a solve job
scipy.optimize.
"""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from sandbox import ROOT

PACKAGE = ROOT / "src" / "brachistochrone"

#: Layer -> the layers it may import (besides itself). ``(top)`` is the package's __init__.
ALLOWED = {
    "core": set(),
    "settings": {"core"},
    "numeric": {"core"},
    "symbolic": {"core", "numeric"},
    "postprocess": {"core", "numeric"},
    "solving": {"core", "numeric", "postprocess"},
    "realization": {"core", "numeric", "postprocess"},
    "audit": {"core", "numeric", "postprocess", "solving", "symbolic"},
    "reporting": {"core", "(top)"},
    "api": {"core", "numeric", "solving", "symbolic"},
    "__main__": {"core", "numeric", "solving", "symbolic", "settings", "api", "reporting"},
    "pipeline": {
        "core",
        "settings",
        "numeric",
        "symbolic",
        "postprocess",
        "realization",
        "solving",
        "audit",
        "reporting",
    },
    "__init__": set(),
}

#: Third-party libraries confined to layers (every other library may go anywhere).
CONFINED = {
    "sympy": {"symbolic"},
    "matplotlib": {"reporting"},
    "casadi": {"audit"},
    "jsonschema": {"settings"},
}


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE)
        layer = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        dotted = ".".join(("brachistochrone", *rel.with_suffix("").parts))
        package = dotted.rsplit(".", 1)[0] if path.name != "__init__.py" else dotted[:-9]
        yield path, layer, package


def imports(path: Path, package: str):
    """``(line, absolute module name)`` of every import statement in ``path``."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[: len(parts) - (node.level - 1)])
                yield node.lineno, f"{base}.{node.module}" if node.module else base
            else:
                yield node.lineno, node.module


def layer_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "(top)"


def test_every_module_belongs_to_a_known_layer():
    unknown = {layer for _path, layer, _pkg in modules()} - set(ALLOWED)
    assert not unknown, f"modules outside the layers of the contract: {unknown}"


def test_imports_follow_the_direction():
    wrong = []
    for path, layer, package in modules():
        for line, module in imports(path, package):
            if module.split(".")[0] != "brachistochrone":
                continue
            target = layer_of(module)
            if target != layer and target not in ALLOWED[layer]:
                wrong.append(f"{path.relative_to(ROOT)}:{line}: {layer} imports {module}")
    assert not wrong, "imports against the direction:\n" + "\n".join(wrong)


def test_heavy_libraries_stay_in_their_layers():
    wrong = []
    for path, layer, package in modules():
        for line, module in imports(path, package):
            library = module.split(".")[0]
            if library in CONFINED and layer not in CONFINED[library]:
                wrong.append(f"{path.relative_to(ROOT)}:{line}: {layer} imports {module}")
    assert not wrong, "libraries outside their layers:\n" + "\n".join(wrong)


def test_the_contract_can_fail(tmp_path):
    """The checks see a lazy import against the direction (inside a function)."""
    path = tmp_path / "bad.py"
    path.write_text("def f():\n    from ..symbolic.model import build\n")
    found = list(imports(path, "brachistochrone.core"))
    assert found == [(2, "brachistochrone.symbolic.model")]
    assert layer_of(found[0][1]) not in ALLOWED["core"]


# -- at run time -----------------------------------------------------------------------------

HEAVY = ("sympy", "matplotlib")


def loaded_modules(code: str) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"],
        cwd=ROOT,
        # No PATH (no compiler): the job must find its integrator in the session's cache,
        # where the fixtures built it, as a solve job finds the one its derive job built.
        env={
            "PYTHONPATH": str(ROOT / "src"),
            "PATH": "",
            "BRACHISTOCHRONE_CACHE": os.environ["BRACHISTOCHRONE_CACHE"],
        },
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return set(json.loads(out.splitlines()[-1]))


def test_workflow_parse_imports_no_heavy_library():
    """What the rules files import when Snakemake parses them (their top-level imports)."""
    lines = set()
    for smk in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        for line in smk.read_text().splitlines():
            if line.startswith(("from brachistochrone", "import yaml")):
                lines.add(line)
    assert lines, "no imports found in the rules files"
    loaded = loaded_modules("\n".join(sorted(lines)))
    assert not [m for m in loaded if m.split(".")[0] in HEAVY]


@pytest.fixture(scope="module")
def code_file(compiled, tmp_path_factory):
    """The generated code of the solve job, its native integrator built in the session's cache
    (else the job, without a compiler, would shoot with scipy, which loads scipy.optimize)."""
    from brachistochrone.numeric import native

    native.build(compiled._c_model())
    path = tmp_path_factory.mktemp("code") / "reduced.py"
    path.write_text(compiled.source)
    return path


def test_solve_job_imports_only_what_it_uses(code_file, tmp_path):
    """Run the solve task itself (as its job does) and look at what it loaded."""
    task = f"""
from brachistochrone.pipeline.solve import solve
solve(case="90", code={str(code_file)!r}, model="as_printed",
      physical=dict(M=20.0, m0=10.0, k=0.4, v_r=10.0, R=0.5, g=9.80665, a=1.0),
      boundary=dict(q1_final_over_a=0.7, q2_final=0.0, q3_final_over_pi=0.5),
      solver=dict(rtol=1e-12, atol=1e-12, backend="auto"), trajectory_points=11,
      solution={str(tmp_path / "s.json")!r}, trajectory={str(tmp_path / "t.csv")!r})
"""
    loaded = loaded_modules(task)
    assert (tmp_path / "s.json").is_file()
    heavy = sorted(m for m in loaded if m.split(".")[0] in HEAVY or m.startswith("scipy.optimize"))
    assert not heavy, f"a solve job loads {heavy[:5]}"
