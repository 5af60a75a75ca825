"""The package modules a workflow script imports, transitively: its rule's ``package`` input.

Snakemake re-runs a script rule when the script changes, not when a module it imports does.
Declaring every package source as an input of every rule re-runs too much (an edit of the
table formatter would re-solve every case); declaring none leaves stale results. The exact
set is the transitive closure of the script's imports inside the package, which can be read
statically from the sources: ``import a.b``, ``from a.b import c`` (``c`` a submodule or a name
of ``a.b``) and relative imports, each importing also the ``__init__`` of every package on the
way. Imports anywhere in a module count (also inside functions: conservative). Dynamic
imports (``importlib``) are invisible; the package does not use them outside its lazy
top-level ``__init__``, which imports nothing eagerly for exactly this reason.
"""

from __future__ import annotations

import ast
from pathlib import Path


class DependencyError(ValueError):
    """An import inside the package cannot be resolved to a source file."""


def package_sources(script, package_dir, package: str = "brachistochrone") -> list[str]:
    """Sources of ``package`` that running ``script`` imports, directly or transitively.

    Parameters
    ----------
    script : path
        A Python file (a workflow script) that imports from ``package``.
    package_dir : path
        Directory of the package's sources (``src/brachistochrone``); the returned paths are
        ``package_dir`` joined with the module's relative path, so a relative ``package_dir``
        gives relative paths (what a Snakemake input should be).
    package : str
        Name of the package.

    Returns
    -------
    list of str
        Sorted paths of the modules (``.py`` files, including the ``__init__.py`` of every
        package traversed). Third-party and standard-library imports are ignored.
    """
    package_dir = Path(package_dir)
    seen: dict[str, Path] = {}
    todo = [(Path(script), None)]  # (file, its dotted module name or None for the script)
    while todo:
        path, name = todo.pop()
        for module in _imported_modules(path, name, package, package_dir):
            for prefix in _prefixes(module):
                if prefix not in seen:
                    seen[prefix] = _source(prefix, package, package_dir)
                    todo.append((seen[prefix], prefix))
    return sorted(str(p) for p in seen.values())


def _prefixes(module: str) -> list[str]:
    """``a.b.c -> [a, a.b, a.b.c]``: importing a module imports every package above it."""
    parts = module.split(".")
    return [".".join(parts[: i + 1]) for i in range(len(parts))]


def _source(module: str, package: str, package_dir: Path) -> Path | None:
    """File of a dotted module of ``package``: ``x/y/__init__.py`` or ``x/y.py``; else None."""
    if not _inside(module, package):
        return None
    base = package_dir.joinpath(*module.split(".")[1:])
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if module != package and base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


def _is_package(path: Path | None) -> bool:
    return path is not None and path.name == "__init__.py"


def _imported_modules(path: Path, name: str | None, package: str, package_dir: Path):
    """Dotted names of the ``package`` modules that ``path`` (module ``name``) imports."""
    tree = ast.parse(path.read_text(), filename=str(path))
    if name is None:
        here = None  # a script outside the package: no relative imports
    else:
        here = name if _is_package(path) else name.rpartition(".")[0]
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names if _inside(a.name, package)]
        elif isinstance(node, ast.ImportFrom):
            base = _absolute(node, here, path)
            if not _inside(base, package):
                continue
            found.append(base)
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                if alias.name == "*":
                    continue
                if _source(sub, package, package_dir) is not None:
                    found.append(sub)
                elif _is_package(_source(base, package, package_dir)):
                    _defined_in_init(alias.name, base, package, package_dir, path)
    for module in found:
        if _source(module, package, package_dir) is None:
            raise DependencyError(f"{path}: imports {module}, which has no source file")
    return found


def _inside(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def _absolute(node: ast.ImportFrom, here: str | None, path: Path) -> str:
    if node.level == 0:
        return node.module or ""
    if here is None:
        raise DependencyError(f"{path}: relative import outside a package")
    parts = here.split(".")
    if node.level - 1 >= len(parts):
        raise DependencyError(f"{path}: relative import beyond the top-level package")
    base = ".".join(parts[: len(parts) - (node.level - 1)])
    return f"{base}.{node.module}" if node.module else base


def _defined_in_init(attr: str, base: str, package: str, package_dir: Path, path: Path) -> None:
    """``from pkg import attr`` where ``attr`` is no submodule must be defined in the __init__.

    A name the ``__init__`` only provides lazily (PEP 562 ``__getattr__``) would hide its
    module from this analysis, so such an import is refused with the module to use instead.
    """
    init = _source(base, package, package_dir)
    tree = ast.parse(init.read_text(), filename=str(init))
    defined = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            defined.add(node.name)
        elif isinstance(node, ast.Assign):
            defined |= {t.id for t in node.targets if isinstance(t, ast.Name)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            defined.add(node.target.id)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            defined |= {(a.asname or a.name).split(".")[0] for a in node.names}
    if attr not in defined:
        raise DependencyError(
            f"{path}: 'from {base} import {attr}': {attr} is not defined in {init} (it is "
            f"loaded lazily); import it from the module that defines it, so the dependency "
            f"can be read off the source"
        )
