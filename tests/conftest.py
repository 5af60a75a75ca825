"""Fixtures the test modules share, and nothing else.

The tiers are markers on the tests themselves (``workflow``, ``slow``; declared in
``pyproject.toml``); tolerances live beside the tests that use them (the shared ones in
``shared_tolerances.py``); running the pipeline in a copy of the repository is ``sandbox.py``.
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
