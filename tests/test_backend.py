"""The shooting's backend "auto": native where a compiler works or the library is cached,
otherwise scipy with one warning line; and where workflow jobs keep the compiled library."""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from sandbox import SMALL_CONFIG, clone, seed_derivations, snakemake, write_config
from shared_tolerances import BACKEND_AGREEMENT_TOL

from brachistochrone import solve
from brachistochrone.numeric import native
from brachistochrone.pipeline import jobs
from brachistochrone.pipeline.derive import prebuild
from brachistochrone.solving import shooting
from brachistochrone.solving.shooting import ShootingMap, choose_backend


@pytest.fixture
def fresh(monkeypatch, tmp_path):
    """An empty cache and a process that has not warned yet."""
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(shooting, "_warned", False)
    return tmp_path / "cache"


def no_compiler(monkeypatch, tmp_path):
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))


def test_auto_is_native_where_a_compiler_works(compiled, params, fresh, capsys):
    assert native.compiler_problem() is None
    assert ShootingMap(params, compiled).backend == "native"
    assert capsys.readouterr().err == ""


def test_auto_gives_the_bytes_of_native(compiled, params):
    """The default changed from native to auto: where a compiler works, nothing else did."""
    a = solve(90.0, params, compiled=compiled, n_points=11)
    b = solve(90.0, params, compiled=compiled, n_points=11, backend="native")
    assert (a.tf, a.p_final, a.residuals, a.nfev) == (b.tf, b.p_final, b.residuals, b.nfev)
    assert np.array_equal(a.y, b.y)


def test_auto_without_a_compiler_uses_scipy_and_says_so_once(
    compiled, params, fresh, monkeypatch, tmp_path, caplog
):
    no_compiler(monkeypatch, tmp_path)
    assert "not found" in native.compiler_problem()
    with caplog.at_level(logging.WARNING, logger="brachistochrone"):
        assert ShootingMap(params, compiled).backend == "scipy"
        assert ShootingMap(params, compiled).backend == "scipy"
    lines = [r.getMessage() for r in caplog.records if r.name == "brachistochrone"]
    assert len(lines) == 1, lines
    assert lines[0].startswith("warning: no working C compiler (")
    assert "no-such-cc" in lines[0] and "slower" in lines[0] and "$CC" in lines[0]
    assert not fresh.exists() or not list(fresh.iterdir())


def test_scipy_fallback_solves_the_same_case(compiled, params, fresh, monkeypatch, tmp_path):
    reference = solve(90.0, params, compiled=compiled, n_points=3)
    no_compiler(monkeypatch, tmp_path)
    fallback = solve(90.0, params, compiled=compiled, n_points=3)
    assert fallback.success
    assert abs(fallback.tf - reference.tf) <= BACKEND_AGREEMENT_TOL


def test_a_cached_library_needs_no_compiler(compiled, params, fresh, monkeypatch, tmp_path, capsys):
    """Built where a compiler is (another $CC, as on a cluster's login node), loaded where none
    is."""
    built = native.NativeIntegrator(compiled.scalar.C_MODEL).path
    no_compiler(monkeypatch, tmp_path)
    assert native.available(compiled.scalar.C_MODEL) is None
    assert native.cached_library(compiled.scalar.C_MODEL) == built
    fresh_model = type(compiled)(compiled.name, compiled.source, compiled.scalar, compiled.vector)
    assert ShootingMap(params, fresh_model).backend == "native"
    assert capsys.readouterr().err == ""


def test_explicit_native_without_a_compiler_fails_clearly(
    compiled, params, fresh, monkeypatch, tmp_path
):
    no_compiler(monkeypatch, tmp_path)
    fresh_model = type(compiled)(compiled.name, compiled.source, compiled.scalar, compiled.vector)
    with pytest.raises(native.NativeBuildError, match="no-such-cc.* not found"):
        ShootingMap(params, fresh_model, backend="native")


def test_a_broken_compiler_is_named(monkeypatch, tmp_path):
    """A compiler that runs but builds nothing (`false`) is not a working one."""
    monkeypatch.setenv("CC", "false")
    assert native.compiler_problem().startswith("'false' cannot build a shared library")


def test_choose_backend_rejects_unknown_names(compiled):
    with pytest.raises(ValueError, match="'fortran' is not one of native, scipy, or auto"):
        choose_backend("fortran", compiled)


def test_derive_builds_the_library_for_the_jobs(compiled, fresh, capsys):
    prebuild(compiled.source)
    (library,) = fresh.glob("*.so")  # beside its SHA-256 record
    assert capsys.readouterr().out == f"native integrator: {library}\n"
    assert native.cached_library(compiled.scalar.C_MODEL) == library


def test_derive_without_a_compiler_says_why(compiled, fresh, monkeypatch, tmp_path, capsys):
    no_compiler(monkeypatch, tmp_path)
    prebuild(compiled.source)
    # the cause, in words other than the run summary's "no working C compiler", which the
    # summary says once for the whole run (test_a_machine_without_a_compiler_solves_a_case)
    assert capsys.readouterr().out.startswith(
        "native integrator not built here: the C compiler does not work ("
    )
    assert not fresh.exists() or not list(fresh.iterdir())


class _Named(list):
    """The part of a Snakemake ``Namedlist`` that :func:`jobs.arguments` reads."""

    def __init__(self, **named):
        super().__init__(named.values())
        self._named = named

    def items(self):
        return self._named.items()


def test_jobs_keep_the_library_under_the_working_directory(monkeypatch, tmp_path):
    """The working directory is what every job shares, on a cluster too (not the home)."""
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", "")  # so that monkeypatch restores it
    monkeypatch.delenv("BRACHISTOCHRONE_CACHE")
    monkeypatch.chdir(tmp_path)
    seen = {}
    job = SimpleNamespace(
        rule="a_rule",
        input=_Named(),
        output=_Named(),
        params=_Named(),
        wildcards=_Named(),
        log=[str(tmp_path / "job.log")],
    )
    jobs.run(job, lambda: seen.update(cache=os.environ["BRACHISTOCHRONE_CACHE"]))
    assert Path(seen["cache"]) == tmp_path / ".snakemake" / "brachistochrone"
    assert native.cache_dir() == tmp_path / ".snakemake" / "brachistochrone"


@pytest.mark.workflow
def test_a_machine_without_a_compiler_solves_a_case(
    snapshot, compiled, params, tmp_path, monkeypatch
):
    """Derive and one solve through Snakemake with $CC missing: the scipy backend, one warning
    in the job's log, the t_f of the native run."""
    repo = clone(snapshot, tmp_path / "repo")
    config = write_config(repo, SMALL_CONFIG)
    monkeypatch.setenv("CC", "/nonexistent/cc")
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(seed_derivations(tmp_path / "cache")))
    target = "results/cases/E0=90/solution.json"
    proc = snakemake(repo, target, "--configfile", config)
    monkeypatch.undo()
    assert proc.returncode == 0, proc.stderr[-3000:]
    log = (repo / "results/logs/solve_E0=90.log").read_text().splitlines()
    warnings = [line for line in log if line.startswith("warning:")]
    assert len(warnings) == 1 and "scipy" in warnings[0], log
    # on the terminal: once, in the run's summary, whatever the number of jobs that shoot
    assert (proc.stdout + proc.stderr).count("no working C compiler") == 1, proc.stderr[-3000:]
    derive_log = (repo / "results/logs/derive.log").read_text()
    assert "native integrator not built here" in derive_log
    assert not list((tmp_path / "cache").glob("shoot_*.so"))  # no integrator was built
    record = json.loads((repo / target).read_text())
    assert (record["backend"], record["backend_used"]) == ("auto", "scipy")  # what auto chose
    reference = solve(90.0, params, compiled=compiled, n_points=3, backend="native")
    assert abs(record["tf"] - reference.tf) <= BACKEND_AGREEMENT_TOL
