"""The package modules a workflow script imports, transitively: its rule's ``package`` input.

Snakemake re-runs a script rule when the script changes, not when a module it imports does.
Declaring every package source as an input of every rule re-runs too much (an edit of the
table formatter would re-solve every case); declaring none leaves stale results. The exact
set is the transitive closure of the script's imports inside the package, which can be read
statically from the sources: ``import a.b``, ``from a.b import c`` (``c`` a submodule or a name
of ``a.b``) and relative imports, each importing also the ``__init__`` of every package on the
way. A module that reads files shipped next to it names them in ``PACKAGE_DATA`` (a tuple
of file names); they count as sources too.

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

from . import parse_cache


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
    data = [path.parent / name for path in files.values() for name in _package_data(path)]
    return sorted(str(p) for p in [*files.values(), *data])


def _package_data(path: Path) -> tuple[str, ...]:
    """The names in a module's top-level ``PACKAGE_DATA = ("file", ...)``: files next to it
    that it reads, which count as its sources too."""
    return tuple(_index(path)["data"])


def _prefixes(module: str) -> list[str]:
    """``a.b.c -> [a, a.b, a.b.c]``: importing a module imports every package above it."""
    parts = module.split(".")
    return [".".join(parts[: i + 1]) for i in range(len(parts))]


@functools.cache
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


def _describe(node) -> list:
    """An import statement as JSON: ``["import", names]`` or ``["from", module, level, names]``."""
    if isinstance(node, ast.Import):
        return ["import", [a.name for a in node.names]]
    return ["from", node.module or "", node.level, [a.name for a in node.names]]


def _compute_index(text: str, path: Path) -> dict:
    """What the closure needs of one module: its import statements by top-level definition
    (``""``: the statements outside definitions), the top-level names each definition refers
    to, and its ``PACKAGE_DATA``."""
    tree = ast.parse(text, filename=str(path))
    definitions = _definitions(tree)
    imports: dict[str, list] = {}
    refers: dict[str, set] = {name: set() for name in definitions}
    data: list = []
    for statement in tree.body:
        owner = statement.name if statement in definitions.values() else ""
        for node in ast.walk(statement):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                imports.setdefault(owner, []).append(_describe(node))
            elif owner and isinstance(node, ast.Name) and node.id in definitions:
                refers[owner].add(node.id)
        if isinstance(statement, ast.Assign) and any(
            isinstance(t, ast.Name) and t.id == "PACKAGE_DATA" for t in statement.targets
        ):
            data = list(ast.literal_eval(statement.value))
    return {
        "imports": imports,
        "refers": {name: sorted(names) for name, names in refers.items()},
        "data": data,
    }


#: Indexes by file path and content hash, kept between parses of the workflow (parse_cache).
_INDEXES: dict | None = None
_CACHE_NAME = "deps"


def _index(path: Path) -> dict:
    """The index of one module (:func:`_compute_index`), from the cache if its text is known."""
    global _INDEXES
    if _INDEXES is None:
        _INDEXES = parse_cache.load(_CACHE_NAME) or {}
    text = path.read_text()
    digest = parse_cache.key(text)
    entry = _INDEXES.get(str(path))
    if entry is None or entry.get("sha") != digest:
        entry = {"sha": digest, **_compute_index(text, path)}
        _INDEXES[str(path)] = entry
        parse_cache.store(_CACHE_NAME, _INDEXES)
    return entry


def _scope(path: Path, names) -> list:
    """The import statements that count when only ``names`` are taken from the module: those
    outside definitions, in the definitions of ``names`` and in the top-level definitions they
    refer to, transitively (all of them when ``names`` is ``WHOLE``)."""
    index = _index(path)
    imports, refers = index["imports"], index["refers"]
    if names is WHOLE:
        return [node for nodes in imports.values() for node in nodes]
    found = list(imports.get("", []))
    todo, seen = [n for n in names if n in refers], set()
    while todo:
        name = todo.pop()
        if name not in seen:
            seen.add(name)
            found += imports.get(name, [])
            todo += [n for n in refers[name] if n not in seen]
    return found


@functools.cache
def _imported_modules(path: Path, name: str | None, names, package: str, package_dir: Path):
    """``(module, restriction)`` of each ``package`` module that ``path`` (module ``name``,
    scanned for ``names`` or whole) imports; the restriction is ``WHOLE`` or the set of
    functions and classes imported from that module."""
    if name is None:
        here = None  # a script outside the package: no relative imports
    else:
        here = name if _is_package(path) else name.rpartition(".")[0]
    found = []
    for statement in _scope(path, names):
        if statement[0] == "import":
            found += [(m, WHOLE) for m in statement[1] if _inside(m, package)]
        else:
            found += _from_import(statement, here, path, package, package_dir)
    for module, _wanted in found:
        if _source(module, package, package_dir) is None:
            raise DependencyError(f"{path}: imports {module}, which has no source file")
    return tuple(found)


def _from_import(statement, here, path, package, package_dir) -> list[tuple]:
    """``(module, restriction)`` pairs of one ``from base import ...`` statement."""
    _kind, module, level, names = statement
    base = _absolute(module, level, here, path)
    if not _inside(base, package):
        return []
    source = _source(base, package, package_dir)
    found, taken, whole = [], set(), False
    for alias in names:
        if alias == "*":
            whole = True
        elif _source(f"{base}.{alias}", package, package_dir) is not None:
            found.append((f"{base}.{alias}", WHOLE))
        elif _is_package(source):
            _defined_in_init(alias, base, package, package_dir, path)
            whole = True
        elif source is not None and alias in _index(source)["refers"]:
            taken.add(alias)
        else:
            whole = True  # a constant or a name the module imports: all of it counts
    if whole or source is None:
        found.append((base, WHOLE))
    elif taken:
        found.append((base, frozenset(taken)))
    return found


def _inside(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def _absolute(module: str, level: int, here: str | None, path: Path) -> str:
    if level == 0:
        return module
    if here is None:
        raise DependencyError(f"{path}: relative import outside a package")
    parts = here.split(".")
    if level - 1 >= len(parts):
        raise DependencyError(f"{path}: relative import beyond the top-level package")
    base = ".".join(parts[: len(parts) - (level - 1)])
    return f"{base}.{module}" if module else base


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
