"""How every artifact states a verdict: the words ``holds``, ``fails`` and ``not evaluated``.

A verdict is the answer to a check with a stated criterion: a Table 1 cell within one unit of
the printed last digit, a claim of the paper's text, transversality (34) at t0, the direct
method's t_f equal to the indirect one, the direct method's mesh refinement converged. Every
file the pipeline writes for people or scripts to read (the CSV tables, the job logs and
``REPLICATION.md``) states it with one of :data:`VERDICTS`, in a column named ``verdict`` (or
``<what>_verdict`` where a row holds more than one). The code keeps booleans and turns them
into words only where it writes (:func:`verdict`); a reader turns them back with
:func:`passed`, which rejects any other spelling instead of guessing.

Why words and not ``True``/``False``: the claims need a third value (the configured cases
cannot decide a claim), a CSV has no boolean type anyway (a script reading ``"False"`` with
the csv module gets a true string), and a column of ``holds``/``fails`` reads as what it means.
Descriptive outcomes that are not pass/fail (``direct shorter``) live in their own columns.

Standard library only.
"""

from __future__ import annotations

#: The check's criterion is met.
HOLDS = "holds"
#: The check's criterion is not met.
FAILS = "fails"
#: The inputs cannot decide the check (e.g. a claim about a trend with a single energy).
NOT_EVALUATED = "not evaluated"
#: Why Table 1's comparison is not evaluated: its table holds the header alone.
NO_PRINTED_ROW = "no printed row among the configured energies"
#: Every verdict word, in this order (for tables and tests).
VERDICTS = (HOLDS, FAILS, NOT_EVALUATED)


def verdict(ok: bool) -> str:
    """The word for a decided check: :data:`HOLDS` if ``ok`` else :data:`FAILS`."""
    return HOLDS if bool(ok) else FAILS


def check(word: str, where: str = "verdict") -> str:
    """``word`` if it is one of :data:`VERDICTS`; else ``ValueError`` naming ``where``."""
    if word not in VERDICTS:
        raise ValueError(f"{where}: {word!r} is not a verdict (one of {', '.join(VERDICTS)})")
    return word


def passed(word: str, where: str = "verdict") -> bool:
    """Whether ``word`` is :data:`HOLDS`; ``ValueError`` if it is not a verdict at all."""
    return check(word, where) == HOLDS


def count(words) -> dict[str, int]:
    """How many of each verdict in ``words`` (every word checked), keys in :data:`VERDICTS`
    order."""
    words = [check(w) for w in words]
    return {v: words.count(v) for v in VERDICTS}
