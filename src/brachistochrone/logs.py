"""The log of a workflow job: what a task prints, and why it failed, in the rule's log file."""

from __future__ import annotations

import contextlib
import sys
import traceback
from pathlib import Path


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
    """Copy stdout and stderr into the log file ``path``; on failure, add the error there.

    The terminal still shows everything; the log keeps it after the job (Snakemake keeps logs
    of failed jobs and points to them), including the solver's diagnostic of a failed case.
    """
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
