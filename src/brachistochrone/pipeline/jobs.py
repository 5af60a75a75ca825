"""Running a task as a workflow job: its keywords from the rule, its log, its failure message.

A workflow script is one line, ``run(snakemake, task)``: the task receives the rule's named
inputs (all but ``package``, which only tracks the sources), outputs, params and wildcards as
keywords, so each name is spelled in the rule and in the task's signature and nowhere else.
What the task prints goes to the rule's log file and, each line labelled with the job (rule,
wildcards, model), to the terminal; at its end every log says which files the job wrote and
how long it took, and on failure the log gets the error too (Snakemake keeps the logs of
failed jobs and points to them). When the task has written its outputs, the job records their
SHA-256 (:mod:`brachistochrone.core.integrity`).

Every job keeps the compiled integrator of the shooting (:mod:`brachistochrone.numeric.native`)
in :data:`NATIVE_CACHE` under the working directory, unless ``$BRACHISTOCHRONE_CACHE`` names
another place: the working directory is the one place every job of a run shares, also on a
cluster, whose nodes may have a home of their own and no C compiler. The derive job builds the
library there where a compiler works (:func:`.derive.derive`); the jobs that shoot load it.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
import time
import traceback
from pathlib import Path

from ..core.defaults import DEFAULTS
from ..core.integrity import record_job

#: Inputs that are not passed to the task: the package sources a rule tracks (see .deps).
TRACKING_INPUTS = ("package",)
#: Wildcards that are not passed: the folders of a model's results and of its paper's figures,
#: which only route the paths (a task that needs the model gets it as a param).
ROUTING_WILDCARDS = ("tree", "figtree")
#: The compiled integrator's cache of workflow jobs, relative to the working directory (in
#: Snakemake's own folder, git-ignored and removed by `make clean`, like its conda envs).
NATIVE_CACHE = os.path.join(".snakemake", "brachistochrone")


class _Labelled:
    """A text stream that copies what is written to the log as it is, and to the terminal
    with the job's label at the start of each line (parallel jobs then stay apart)."""

    def __init__(self, terminal, log, label: str):
        self.terminal, self.log, self.prefix = terminal, log, f"[{label}] "
        self._at_line_start = True

    def write(self, text: str) -> int:
        self.log.write(text)
        for piece in text.splitlines(keepends=True):
            if self._at_line_start:
                self.terminal.write(self.prefix)
            self.terminal.write(piece)
            self._at_line_start = piece.endswith("\n")
        return len(text)

    def flush(self) -> None:
        self.log.flush()
        self.terminal.flush()


@contextlib.contextmanager
def logged(path, label: str = "job"):
    """Copy stdout and stderr into the log file ``path`` (and, labelled, to the terminal); on
    failure, add the error there. What the package logs (logger ``brachistochrone``: the
    warning that the shooting falls back to scipy) goes to the log file only: the run's
    summary says it once for all jobs."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with Path(path).open("w") as log:
        out, err = sys.stdout, sys.stderr
        sys.stdout, sys.stderr = _Labelled(out, log, label), _Labelled(err, log, label)
        logger = logging.getLogger("brachistochrone")
        handler = logging.StreamHandler(log)
        logger.addHandler(handler)
        logger.propagate = False
        try:
            yield
        except BaseException as exc:
            log.write("".join(traceback.format_exception_only(exc)))
            raise
        finally:
            sys.stdout, sys.stderr = out, err
            logger.removeHandler(handler)
            logger.propagate = True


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


def label(snakemake) -> str:
    """How the job is named on the terminal: its rule, wildcards and model where it is not the
    default (``as_printed``), e.g. ``solve E0=90 consistent``."""
    parts = [snakemake.rule]
    parts += [f"{k}={v}" for k, v in snakemake.wildcards.items() if k not in ROUTING_WILDCARDS]
    model = dict(snakemake.params.items()).get("model")
    if model is not None and model != DEFAULTS["model"]:
        parts.append(str(model))
    return " ".join(parts)


def run(snakemake, task) -> None:
    """Run ``task(**arguments(snakemake))`` with its output and errors in the job's log, say
    what it wrote and how long it took, then record it
    (:func:`brachistochrone.core.integrity.record_job`)."""
    os.environ.setdefault("BRACHISTOCHRONE_CACHE", os.path.abspath(NATIVE_CACHE))
    start = time.perf_counter()
    with logged(snakemake.log[0], label(snakemake)):
        task(**arguments(snakemake))
        for path in snakemake.output:
            print(f"wrote {path} ({Path(path).stat().st_size} bytes)")
        print(f"done in {time.perf_counter() - start:.2f} s")
        record_job(snakemake.rule, snakemake.output, snakemake.input)
