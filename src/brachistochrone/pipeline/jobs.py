"""Running a task as a workflow job: its keywords from the rule, its log, its failure message.

A workflow script is one line, ``run(snakemake, task)``: the task receives the rule's named
inputs (all but ``package``, which only tracks the sources), outputs, params and wildcards as
keywords, so each name is spelled in the rule and in the task's signature and nowhere else.
What the task prints goes to the terminal and to the rule's log file; on failure the log gets
the error too (Snakemake keeps the logs of failed jobs and points to them).

Every job keeps the compiled integrator of the shooting (:mod:`brachistochrone.numeric.native`)
in :data:`NATIVE_CACHE` under the working directory, unless ``$BRACHISTOCHRONE_CACHE`` names
another place: the working directory is the one place every job of a run shares, also on a
cluster, whose nodes may have a home of their own and no C compiler. The derive job builds the
library there where a compiler works (:func:`.derive.derive`); the jobs that shoot load it.
"""

from __future__ import annotations

import contextlib
import os
import sys
import traceback
from pathlib import Path

#: Inputs that are not passed to the task: the package sources a rule tracks (see .deps).
TRACKING_INPUTS = ("package",)
#: Wildcards that are not passed: the folder of a model's results, which only routes the
#: paths (the task gets the model itself as a param).
ROUTING_WILDCARDS = ("tree",)
#: The compiled integrator's cache of workflow jobs, relative to the working directory (in
#: Snakemake's own folder, git-ignored and removed by `make clean`, like its conda envs).
NATIVE_CACHE = os.path.join(".snakemake", "brachistochrone")


class _Tee:
    """A text stream writing to several streams at once."""

    def __init__(self, *streams):
        self.streams = streams

    def write(self, text: str) -> int:
        for stream in self.streams:
            stream.write(text)
        return len(text)

    def flush(self) -> None:
        for stream in self.streams:
            stream.flush()


@contextlib.contextmanager
def logged(path):
    """Copy stdout and stderr into the log file ``path``; on failure, add the error there."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with Path(path).open("w") as log:
        out, err = sys.stdout, sys.stderr
        sys.stdout, sys.stderr = _Tee(out, log), _Tee(err, log)
        try:
            yield
        except BaseException as exc:
            log.write("".join(traceback.format_exception_only(exc)))
            raise
        finally:
            sys.stdout, sys.stderr = out, err


def _named(items, what: str) -> dict:
    """The named entries of a Snakemake ``Namedlist``; every entry must have a name."""
    named = dict(items.items())
    count = sum(len(v) if isinstance(v, list) else 1 for v in named.values())
    if count != len(items):
        raise TypeError(f"every {what} of a rule run by a task must be named")
    return {k: (list(v) if isinstance(v, list) else v) for k, v in named.items()}


def arguments(snakemake) -> dict:
    """The task's keywords: named inputs (but :data:`TRACKING_INPUTS`), outputs, params and
    wildcards (but :data:`ROUTING_WILDCARDS`) of the job; a name used twice is an error of the
    rule."""
    parts = [
        {k: v for k, v in _named(snakemake.input, "input").items() if k not in TRACKING_INPUTS},
        _named(snakemake.output, "output"),
        dict(snakemake.params.items()),
        {k: v for k, v in snakemake.wildcards.items() if k not in ROUTING_WILDCARDS},
    ]
    kwargs: dict = {}
    for part in parts:
        twice = set(kwargs) & set(part)
        if twice:
            raise TypeError(f"names used twice in the rule: {', '.join(sorted(twice))}")
        kwargs.update(part)
    return kwargs


def run(snakemake, task) -> None:
    """Run ``task(**arguments(snakemake))`` with its output and errors in the job's log."""
    os.environ.setdefault("BRACHISTOCHRONE_CACHE", os.path.abspath(NATIVE_CACHE))
    with logged(snakemake.log[0]):
        task(**arguments(snakemake))
