"""Shared test fixtures and the named tolerances of the test suite (each with its reason)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import shutil  # noqa: E402
from pathlib import Path  # noqa: E402
from types import SimpleNamespace  # noqa: E402

import pytest  # noqa: E402

from brachistochrone.core.params import Params  # noqa: E402
from brachistochrone.symbolic.compile import compile_model  # noqa: E402

#: Invariants of the singular arc (H^a, {H^a, H0}, H) along an integrated extremal: the
#: integration runs at rtol = 1e-12, so they may drift to ~1e-9 relative over a trajectory.
INVARIANT_TOL = 1e-8

#: Finite-difference check of derivatives: central differences with h ~ 1e-6 are accurate to
#: ~1e-8 relative (h^2 truncation against 1e-16/h round-off).
FD_REL_TOL = 1e-6


#: Fixtures that run the pipeline (Snakemake, in a temporary copy of the repository): a test
#: using one belongs to the `workflow` tier (`make test`, not `make test-fast`). Tests that
#: call snakemake themselves carry the mark explicitly.
WORKFLOW_FIXTURES = {
    "snapshot",
    "small_run",
    "second_run",
    "finished",
    "dag_rules",
    "default_run",
    "figure_run",
    "failed_run",
    "rejections",
    "repaired",
    "apart",
}


#: Fixtures that solve many cases (the realization of 7 cases x 2 models): a test using one is
#: `slow` (`make test`, not `make test-fast`, which must stay within a minute).
SLOW_FIXTURES = {"solved"}


#: ``make test`` runs the tests on two pytest-xdist workers, each taking whole modules (see
#: :func:`pytest_xdist_make_scheduler`). The small config's run (``small_run``) is made once
#: for both workers (under a file lock, by the first that needs it); the second, interrupted
#: run (``second_run``) keeps the state of its interrupts in memory, so the modules using it
#: go to one worker together (collecting a module that uses it without being listed here is
#: an error).
SHARED_RUNS = {"second_run"}
SHARED_MODULES = {"test_determinism", "test_interrupt"}

#: The modules that take longest (each a pipeline run or more), longest first: handed out
#: first, so that the short ones fill the end of both workers' time (the unit sharing the
#: second run comes first of all; the small run is made while the other worker runs the
#: default config, so neither waits for it).
LONG_MODULES = (
    "test_workflow",
    "test_integrity",
    "test_staleness",
    "test_config_errors",
    "test_figures",
    "test_failures",
    "test_realization",
    "test_derivation",
)


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Tier markers from the fixtures a test uses; the modules in the order of
    :data:`LONG_MODULES`."""
    for item in items:
        names = set(getattr(item, "fixturenames", ()))
        if WORKFLOW_FIXTURES & names:
            item.add_marker(pytest.mark.workflow)
        if SLOW_FIXTURES & names:
            item.add_marker(pytest.mark.slow)
        module = item.module.__name__
        if SHARED_RUNS & names and module not in SHARED_MODULES:
            raise pytest.UsageError(
                f"{module} uses {sorted(SHARED_RUNS & names)}: add it to SHARED_MODULES in "
                "tests/conftest.py (so that one worker runs it with the other users of the run)"
            )

    def order(item) -> int:
        module = item.module.__name__
        if module in SHARED_MODULES:
            return -1
        return LONG_MODULES.index(module) if module in LONG_MODULES else len(LONG_MODULES)

    items.sort(key=order)  # stable


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """pytest-xdist's ``loadscope`` (whole modules to a worker, in collection order), with the
    modules of :data:`SHARED_MODULES` as one unit. (Its ``loadgroup`` would say the same with
    marks, but pytest-xdist 3.8 loses the marks with pytest 9.2: pytest-xdist issue 1386.)"""
    from xdist.scheduler import LoadScopeScheduling

    class SharedRunsScheduling(LoadScopeScheduling):
        def _split_scope(self, nodeid: str) -> str:
            module = nodeid.split("::", 1)[0]
            return "second run" if Path(module).stem in SHARED_MODULES else module

    config.option.loadscopereorder = False
    return SharedRunsScheduling(config, log)


#: (module, test) of the SLURM study that :func:`_slurm_study_in_background` starts early.
SLURM_STUDY_TEST = ("test_slurm", "test_small_study_runs_on_slurm")


@pytest.fixture(scope="session", autouse=True)
def _slurm_study_in_background(request, tmp_path_factory):
    """The SLURM study of ``tests/test_slurm.py`` started at the first test of the first worker
    (``gw0``), when that test is selected and SLURM is here: it waits a minute on the cluster,
    not on the CPU, while the other tests run (its test, among the short modules, waits for
    what is left). The worker ends after it, so that no run outlives the session."""
    import os

    first = os.environ.get("PYTEST_XDIST_WORKER", "gw0") == "gw0"
    if not first or not any(
        (i.module.__name__, i.name) == SLURM_STUDY_TEST for i in request.session.items
    ):
        yield
        return
    from test_slurm import finished_study, start_study, study_folder

    folder = study_folder(tmp_path_factory)
    started = start_study(folder)
    yield
    if started:
        finished_study(folder)


@pytest.fixture(scope="session")
def compiled():
    """Generated code of the default (as printed) model, derived once per test session."""
    return compile_model("as_printed")


@pytest.fixture(scope="session")
def params():
    return Params()


@pytest.fixture(autouse=True)
def _reset_matplotlib():
    """Every test starts from matplotlib's defaults (figures closed, rcParams reset)."""
    yield
    import matplotlib.pyplot as plt

    plt.close("all")
    matplotlib.rcdefaults()


#: An independent re-integration (LSODA, another method) of a converged extremal must hit the
#: initial conditions to this: both integrators are run at 1e-12, their difference is ~1e-10.
REINTEGRATION_TOL = 1e-8


#: K of eq. (39) is symmetric by the Jacobi identity; the generated entries K12 and K21 are two
#: different cse'd expressions, equal to round-off amplified by cancellation: measured <= 4e-10
#: relative along the solved cases.
KELLEY_SYMMETRY_TOL = 1e-8

#: d^2 H^a/dt^2 at the singular control vanishes up to the cancellation of its terms, each of
#: size ~|K| |u|: relative 1e-9 of that scale leaves room over the ~1e-12 seen.
KELLEY_SINGULAR_TOL = 1e-9

#: Euler-Savary check of the centrodes: curvatures from second finite differences on a grid
#: of 20001 points (h ~ 3e-5 s) agree with -p3/|v_b| to ~1e-7 relative (h^2 truncation).
CURVATURE_REL_TOL = 1e-5


@pytest.fixture(scope="session")
def snapshot(tmp_path_factory):
    """The repository's files at the start of the session, as a git work tree of one commit.

    The workflow runs that are compared are made in copies of this one snapshot, so they run
    the same files and the same commit even while the repository is being edited.
    """
    from sandbox import copy_repo

    return copy_repo(tmp_path_factory.mktemp("snapshot"), git=True)


@pytest.fixture(scope="session")
def small_run(snapshot, tmp_path_factory):
    """The pipeline run once from clean on the small config, in a copy of the snapshot.

    Made once per test run, by the first worker that needs it, in the folder the workers
    share; tests compare against it or work on copies of it (a dry run in it changes
    nothing); see ``tests/sandbox.py``.
    """
    import fcntl

    from sandbox import SMALL_CONFIG, clone, shared_temp, snakemake, write_config

    root = shared_temp(tmp_path_factory)
    repo, done = root / "small_run", root / "small_run.done"
    with (root / "small_run.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            shutil.rmtree(repo, ignore_errors=True)
            clone(snapshot, repo)
            config = write_config(repo, SMALL_CONFIG)
            proc = snakemake(repo, "--configfile", config)
            assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
            done.touch()
    return repo


@pytest.fixture(scope="session")
def second_run(snapshot, tmp_path_factory):
    """A second clean run of the small config, in another directory, interrupted on its way.

    It is stopped twice: by Ctrl-C (SIGINT to the whole process group, so the running jobs
    die mid-way) once the first case is solved, and by ``kill -TERM`` of Snakemake alone (it
    lets the running jobs finish) once more artifacts exist; then a plain rerun completes it.
    The
    determinism tests compare its bytes with the small run's (a run that was interrupted and
    resumed, in another directory, must give the bytes of an uninterrupted one), the
    interruption tests check how it stopped and resumed. It shares the cache of derivations
    and integrators (``test_derivation`` checks that a cached derivation is the derived one).
    """
    import os
    import signal

    from sandbox import SMALL_CONFIG, clone, files_under, interrupt, snakemake, write_config

    repo = clone(snapshot, tmp_path_factory.mktemp("second_run"))
    logs = tmp_path_factory.mktemp("second_run_logs")
    args = ["--configfile", write_config(repo, SMALL_CONFIG)]
    first_case = repo / "results" / "cases" / "E0=90" / "solution.json"
    rc_int = interrupt(
        repo, args, logs / "int.log",
        ready=lambda r: first_case.exists(),
        send=lambda p: os.killpg(p.pid, signal.SIGINT),
    )  # fmt: skip
    after_int = files_under(repo)
    rc_term = interrupt(
        repo, args, logs / "term.log",
        ready=lambda r: len(files_under(r) - after_int) >= 2,
        send=lambda p: p.send_signal(signal.SIGTERM),
    )  # fmt: skip
    final = snakemake(repo, *args)
    return SimpleNamespace(repo=repo, rc_int=rc_int, rc_term=rc_term, final=final, logs=logs)


#: Native (C) and scipy DOP853 take the same steps with the same tableau; their end states and
#: dense outputs differ only by summation order: measured 2e-14, allowed 1e-12.
NATIVE_SCIPY_TOL = 1e-12

#: Variational Jacobian against central differences with h = 1e-5 |z|: truncation ~h^2 |r'''|
#: and integration noise ~1e-14 / h leave ~1e-8 relative; 1e-6 of the largest entry.
JACOBIAN_FD_TOL = 1e-6

#: Both backends converge to residuals <= 1e-10 with differently computed Jacobians: their
#: roots agree to ~1e-12 in t_f and p(t_f); 1e-9 is the stability promise of the replication.
BACKEND_AGREEMENT_TOL = 1e-9

#: Ratios of costate components at t0 that the singular surface fixes exactly (R^2 or 1):
#: the costates come from an integration at rtol = 1e-12, so ~1e-10 relative; 1e-8 allowed.
TRANSVERSALITY_TOL = 1e-8

#: Direct method on the particle brachistochrone: its mesh refinement stops when t_f changes by
#: at most direct.TF_TOL = 1e-7 s between levels; the remaining discretisation error is of that
#: size, so 1e-6 s (ten times) is "matched to mesh accuracy".
DIRECT_TF_TOL = 1e-6

#: Final velocities of the direct method: the minimum time does not depend on them to first
#: order (v(t_f) = 0, eq. 36), so the NLP fixes them only weakly; ~1e-3 measured at 1e-7 in t_f.
DIRECT_VELOCITY_TOL = 5e-3
