"""The pinned requirements: one version per package, the runtime free of development tools and
optional extras, and pyproject.toml naming only what the files pin."""

from __future__ import annotations

import re
import tomllib

from sandbox import ROOT

from brachistochrone import __version__

REQUIREMENTS = ROOT / "requirements"
#: Installed only by `make test` (dev.txt), never by `make replicate` (runtime.txt).
DEV_ONLY = {"ruff", "black", "snakefmt", "pytest"}


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def pins(name: str) -> dict[str, str]:
    """``{package: version}`` of requirements/<name>.txt and the files it includes (-r)."""
    found: dict[str, str] = {}
    for line in (REQUIREMENTS / f"{name}.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("-r "):
            found.update(pins(line[3:].strip().removesuffix(".txt")))
            continue
        package, sep, version = line.partition("==")
        assert sep and re.fullmatch(r"[\w.+!-]+", version), f"{name}.txt: not an exact pin: {line}"
        assert canonical(package) not in found, f"{name}.txt: {package} pinned twice"
        found[canonical(package)] = version
    return found


def own_pins(name: str) -> dict[str, str]:
    """The pins written in requirements/<name>.txt itself (not included ones)."""
    included = {}
    for line in (REQUIREMENTS / f"{name}.txt").read_text().splitlines():
        if line.startswith("-r "):
            included.update(pins(line[3:].strip().removesuffix(".txt")))
    return {k: v for k, v in pins(name).items() if k not in included}


def test_each_version_is_written_once():
    seen: dict[str, str] = {}
    for path in sorted(REQUIREMENTS.glob("*.txt")):
        for package in own_pins(path.stem):
            assert package not in seen, f"{package} pinned in {seen.get(package)} and {path.name}"
            seen[package] = path.name


def test_runtime_holds_no_development_tool_or_extra():
    runtime = pins("runtime")
    assert not DEV_ONLY & set(runtime)
    assert not set(own_pins("direct")) & set(runtime)
    assert not set(own_pins("slurm")) & set(runtime)


def test_development_holds_the_runtime_and_the_direct_extra():
    """dev.txt: the runtime, the direct extra and the tools. The slurm extra is not in it:
    make test installs slurm.txt's own pins beside the venv (Makefile, .slurm-extra), where
    the snakemake runs of the tests other than the SLURM ones do not import its pandas."""
    dev = pins("dev")
    for name in ("runtime", "direct"):
        assert pins(name).items() <= dev.items(), name
    assert DEV_ONLY <= set(dev)
    assert not set(own_pins("slurm")) & set(dev)
    makefile = (ROOT / "Makefile").read_text()
    assert "test: venv-dev $(VENV)/.slurm-extra lint" in makefile
    assert "--no-deps --target $(SLURM_EXTRA)" in makefile


def test_pyproject_names_only_what_the_files_pin():
    """pyproject.toml lists names without versions (nothing to drift); each is pinned."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    groups = {"runtime": project["dependencies"], **project["optional-dependencies"]}
    assert set(groups) == {"runtime", "direct", "slurm"}
    for group, names in groups.items():
        for name in names:
            assert re.fullmatch(r"[\w.-]+", name), f"{group}: {name!r} states a version"
            assert canonical(name) in own_pins(group) or canonical(name) in pins("runtime"), name
        if group != "runtime":
            assert {canonical(n) for n in names} == set(own_pins(group)), group


def test_package_version_is_stated_once():
    """pyproject.toml and brachistochrone.__version__ must not drift apart."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["version"] == __version__
