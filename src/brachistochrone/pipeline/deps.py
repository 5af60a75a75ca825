"""The package modules a workflow script imports, transitively: its rule's ``package`` input.

Snakemake re-runs a script rule when the script changes, not when a module it imports does.
Declaring every package source as an input of every rule re-runs too much (an edit of the
table formatter would re-solve every case); declaring none leaves stale results. The exact
set is the transitive closure of the script's imports inside the package, which can be read
statically from the sources: ``import a.b``, ``from a.b import c`` (``c`` a submodule or a name
of ``a.b``) and relative imports, each importing also the ``__init__`` of every package on the
way.

Granularity. A module imported as a whole counts with every import it makes anywhere (also
inside functions: conservative). A module from which only functions or classes are imported
(``from a.b import f``) counts with its top-level imports and the imports inside ``f`` and
inside the top-level functions and classes ``f`` refers to, transitively: so a pipeline module
holding the tasks of several rules, each importing its physics inside the task, gives each
rule exactly its own sources. Dynamic imports (``importlib``) are invisible; the package does
not use them outside its lazy top-level ``__init__``, which imports nothing eagerly for exactly
this reason.

Why not :mod:`modulefinder`: it follows every import, the standard library's and numpy's too,
by compiling them (measured ~50x slower than this), and it has no function granularity.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path


class DependencyError(ValueError):
    """An import inside the package cannot be resolved to a source file."""


#: Restriction of a module's scan: ``None`` (the whole module) or the names imported from it.
WHOLE = None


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
    scanned: dict[str, frozenset | None] = {}  # module -> names scanned (WHOLE: all of it)
    files: dict[str, Path] = {}
    todo = [(Path(script), None, WHOLE)]  # (file, dotted module name or None, restriction)
    while todo:
        path, name, names = todo.pop()
        for module, wanted in _imported_modules(path, name, names, package, package_dir):
            for prefix in _prefixes(module):
                want = wanted if prefix == module else WHOLE
                files.setdefault(prefix, _source(prefix, package, package_dir))
                if prefix in scanned:
                    old = scanned[prefix]
                    if old is WHOLE:
                        continue
                    new = WHOLE if want is WHOLE else old | want
                    if new == old:
                        continue
                else:
                    new = want
                scanned[prefix] = new
                todo.append((files[prefix], prefix, new))
    return sorted(str(p) for p in files.values())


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


@functools.cache
def _parse(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), filename=str(path))


def _definitions(tree: ast.Module) -> dict[str, ast.AST]:
    """Top-level functions and classes of a module, by name."""
    return {
        node.name: node
        for node in tree.body
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef))
    }


def _scope(tree: ast.Module, names) -> list[ast.AST]:
    """The nodes whose imports count when only ``names`` are taken from the module: every
    top-level statement that is not a definition, the definitions of ``names``, and those of
    the top-level definitions they refer to, transitively."""
    if names is WHOLE:
        return [tree]
    definitions = _definitions(tree)
    nodes = [node for node in tree.body if node not in definitions.values()]
    todo, seen = [n for n in names if n in definitions], set()
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        nodes.append(definitions[name])
        for node in ast.walk(definitions[name]):
            if isinstance(node, ast.Name) and node.id in definitions and node.id not in seen:
                todo.append(node.id)
    return nodes


def _imported_modules(path: Path, name: str | None, names, package: str, package_dir: Path):
    """``(module, restriction)`` of each ``package`` module that ``path`` (module ``name``,
    scanned for ``names`` or whole) imports; the restriction is ``WHOLE`` or the set of
    functions and classes imported from that module."""
    tree = _parse(path)
    if name is None:
        here = None  # a script outside the package: no relative imports
    else:
        here = name if _is_package(path) else name.rpartition(".")[0]
    found = []
    for scope in _scope(tree, names):
        for node in ast.walk(scope):
            if isinstance(node, ast.Import):
                found += [(a.name, WHOLE) for a in node.names if _inside(a.name, package)]
            elif isinstance(node, ast.ImportFrom):
                found += _from_import(node, here, path, package, package_dir)
    for module, _wanted in found:
        if _source(module, package, package_dir) is None:
            raise DependencyError(f"{path}: imports {module}, which has no source file")
    return found


def _from_import(node: ast.ImportFrom, here, path, package, package_dir) -> list[tuple]:
    """``(module, restriction)`` pairs of one ``from base import ...`` statement."""
    base = _absolute(node, here, path)
    if not _inside(base, package):
        return []
    source = _source(base, package, package_dir)
    found, taken, whole = [], set(), False
    for alias in node.names:
        if alias.name == "*":
            whole = True
        elif _source(f"{base}.{alias.name}", package, package_dir) is not None:
            found.append((f"{base}.{alias.name}", WHOLE))
        elif _is_package(source):
            _defined_in_init(alias.name, base, package, package_dir, path)
            whole = True
        elif source is not None and alias.name in _definitions(_parse(source)):
            taken.add(alias.name)
        else:
            whole = True  # a constant or a name the module imports: all of it counts
    if whole or source is None:
        found.append((base, WHOLE))
    elif taken:
        found.append((base, frozenset(taken)))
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
    tree = _parse(init)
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
