"""Fixtures the test modules share, and nothing else.

The tiers are markers on the tests themselves (``workflow``, ``slow``; declared in
``pyproject.toml``); tolerances live beside the tests that use them (the shared ones in
``shared_tolerances.py``); running the pipeline in a copy of the repository is ``sandbox.py``.

* **unit and property tests** (``make test-fast``): the derivation (the reduced right-hand side
  against central differences of H; d/dt{H^a,H0} = 0 with the generated control; H^a,
  {H^a,H0}, H at round-off along the full 14-dimensional system), Newton on systems with known
  roots, the solver (cold starts, boundary conditions re-checked with another integrator,
  tolerance halving, failures), the native and scipy backends, Brent's bounded minimisation
  against scipy's bit for bit, Kelley's matrix, centrodes of a disk on a line and on a circle,
  the rolling on closed forms (a disk down an incline, a = g sin(alpha)/(1 + I/(m R^2))), the
  import contract of the layers (``test_layers.py``), the configuration and the API's
  validation, the report's template, the artifact catalog's layouts, the checked derivation
  cache;
* **slow**: the realization of every case of both models, the direct method against the
  indirect extremal, the figures drawn twice;
* **workflow**: the pipeline itself, in temporary copies of the repository, on the test
  configurations of ``.test/config/``: the default config with the Table 1 diff, determinism
  (two clean runs, same manifest), staleness, interrupts, failures, bad configurations, runs
  apart, the corruption matrix (each kind of artifact x each kind of damage: named, rebuilt,
  clean manifest), a damaged derivation cache, the Snakemake report built with the runtime
  requirements alone (and rendered by headless Chromium where it is installed), a reduced map
  (every point, its failures, the paper's point against the run and the CLI, a damaged chunk
  solved again alone), the commands of the README's "Running parts of it" as written (each in
  a copy of the small configuration's finished run), the workflow as a module
  (``workflow/README.md``: a folder of the user's beside a copy), and the parameter study and a
  map on SLURM (``.ci/slurm.sh`` starts a one-node cluster; skipped without one).

``make test`` runs them on two pytest-xdist workers (``--dist loadfile``: each module on one
worker, the modules that run the pipeline several times handed out first, longest first, so
that both workers end together; the small config's run is made once for both, by the first
that needs it). The tests and their pipeline runs share one cache of derivations and compiled
integrators (``$TMPDIR/brachistochrone-tests-<uid>``, or ``$BRACHISTOCHRONE_CACHE``): the first
session on a machine derives and compiles both models (on a 2-core machine 10-15 s longer),
later ones reuse them.
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402
import sandbox  # noqa: E402

from brachistochrone.core.params import Params  # noqa: E402
from brachistochrone.symbolic.compile import compile_model  # noqa: E402


@pytest.fixture(scope="session", autouse=True)
def _shared_cache():
    """The test processes keep their derivations and compiled integrators in the cache that the
    pipeline runs of the tests share (:data:`sandbox.SHARED_CACHE`), unless the environment
    names one: each is then made once per session, by the first test or run that needs it."""
    with pytest.MonkeyPatch.context() as patch:
        if "BRACHISTOCHRONE_CACHE" not in os.environ:
            patch.setenv("BRACHISTOCHRONE_CACHE", str(sandbox.SHARED_CACHE))
        yield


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


@pytest.fixture(scope="session")
def snapshot(tmp_path_factory):
    """The repository's files at the start of the session, as a git work tree of one commit.

    The workflow runs that are compared are made in copies of this one snapshot, so they run
    the same files and the same commit even while the repository is being edited.
    """
    return sandbox.copy_repo(tmp_path_factory.mktemp("snapshot"), git=True)


@pytest.fixture(scope="session")
def small_run(snapshot, tmp_path_factory):
    """The pipeline run once from clean on the small config, in a copy of the snapshot.

    Made once per test run, by the first pytest-xdist worker that needs it, in the folder the
    workers share (:func:`sandbox.made_once`); tests compare against it or work on copies of
    it (a dry run in it changes nothing).
    """

    def build(repo):
        sandbox.clone(snapshot, repo)
        config = sandbox.write_config(repo, sandbox.SMALL_CONFIG)
        proc = sandbox.snakemake(repo, "--configfile", config)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]

    return sandbox.made_once(sandbox.shared_temp(tmp_path_factory) / "small_run", build)
