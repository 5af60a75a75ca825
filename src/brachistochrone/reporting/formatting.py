"""How the reports print numbers: the formatting filters of their templates.

The second of the report's three parts (:mod:`.numbers`, formatting, :mod:`.rendering`). The
numbers are stored at full precision; a template prints each one through a filter of
:data:`FILTERS`, so that the precision of a printed number sits next to the sentence printing
it. :func:`finalize` refuses, for every ``{{ value }}``, ``None``, empty text and any float not
formatted by a filter: no sentence is written with an empty, missing or unformatted value.
"""

from __future__ import annotations

import math


def _number(value, name: str) -> float:
    """The float a formatting filter prints; anything else is a template error."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"report template: filter {name!r} got {value!r}, not a number")
    if not math.isfinite(value):
        raise ValueError(f"report template: filter {name!r} got {value!r}")
    return float(value)


def fixed(value, digits: int) -> str:
    """``digits`` decimals: ``fixed(0.8721, 6) -> "0.872100"``."""
    return f"{_number(value, 'fixed'):.{digits}f}"


def signed(value, digits: int) -> str:
    """``digits`` decimals with a sign: ``signed(0.427, 3) -> "+0.427"``."""
    return f"{_number(value, 'signed'):+.{digits}f}"


def sig(value, digits: int) -> str:
    """``digits`` significant digits (``g``): ``sig(203.3218828, 4) -> "203.3"``."""
    return f"{_number(value, 'sig'):.{digits}g}"


def sci(value, digits: int, sign: bool = True) -> str:
    """Scientific notation, signed unless ``sign=False``: ``sci(2.33e-8, 2) -> "+2.33e-08"``."""
    number = _number(value, "sci")
    return f"{number:+.{digits}e}" if sign else f"{number:.{digits}e}"


def pct(value, digits: int, sign: bool = False) -> str:
    """A fraction as per cent: ``pct(-0.2317, 2, sign=True) -> "-23.17 %"``."""
    percent = 100 * _number(value, "pct")
    return f"{percent:+.{digits}f} %" if sign else f"{percent:.{digits}f} %"


def duration(value) -> str:
    """Seconds, in ms below one second: ``duration(0.0577) -> "57.7 ms"``,
    ``duration(3.761) -> "3.76 s"``."""
    seconds = _number(value, "duration")
    return f"{1000 * seconds:.1f} ms" if abs(seconds) < 1 else f"{seconds:.2f} s"


def cell(value) -> str:
    """Text for a Markdown table cell: ``|`` escaped (claims quote ``|F_T|/F_N``)."""
    if not isinstance(value, str):
        raise ValueError(f"report template: filter 'cell' got {value!r}, not text")
    return value.replace("|", r"\|")


#: The formatting filters the template uses, by name.
FILTERS = {
    "fixed": fixed,
    "signed": signed,
    "sig": sig,
    "sci": sci,
    "pct": pct,
    "duration": duration,
    "cell": cell,
}


def finalize(value):
    """Every ``{{ value }}``: text that is not empty or a count; a float must have been
    formatted by a filter (its precision is a decision of the template, not of ``str``)."""
    if value is None or isinstance(value, (bool, float, dict, list)):
        raise ValueError(f"report template: {value!r} printed as is (format numbers with a filter)")
    if isinstance(value, str) and not value.strip():
        raise ValueError("report template: an empty value")
    return value
