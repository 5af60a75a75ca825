"""How the reports are written: their Jinja2 templates filled from the numbers.

The third of the report's three parts (:mod:`.numbers`, :mod:`.formatting`, rendering). The
prose lives in the templates of ``templates/``; :func:`environment` loads them strict (an
undefined name fails), without escaping (Markdown), with the filters of :mod:`.formatting`
and its :func:`~.formatting.finalize`. :func:`write_report` writes ``REPLICATION.md`` and the
numbers it states only when both are complete. The output depends on the inputs only (no
clock, no machine): the same results give the same bytes.
"""

from __future__ import annotations

from pathlib import Path

from ..core import catalog
from . import numbers as report_numbers
from .formatting import FILTERS, finalize

#: The template of the replication report, next to this module (a source of the report rule:
#: see :mod:`brachistochrone.pipeline.deps`).
PACKAGE_DATA = ("templates/REPLICATION.md.j2",)
TEMPLATE = Path(__file__).parent / PACKAGE_DATA[0]

#: Starts of the Markdown lines that begin a block (a heading, a table row, a list item).
BLOCK_STARTS = ("#", "|", "- ")


def environment():
    """The Jinja2 environment of the reports: strict, no escaping (Markdown), filters."""
    import jinja2

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE.parent)),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        finalize=finalize,
    )
    env.filters.update(FILTERS)
    return env


def unwrap(text: str) -> str:
    """Join the wrapped lines of each paragraph and list item into one line.

    The template wraps its prose at 100 columns to be read and reviewed; where a value's width
    varies, the wrapped output would be ragged. Markdown renders both the same, so each
    paragraph and each list item becomes one line: a line continues the one before unless
    either is blank, or it (without its indent) starts a block (:data:`BLOCK_STARTS`), or the
    one before is a heading or a table row.
    """
    out: list[str] = []
    for line in text.split("\n"):
        body = line.lstrip()
        previous = out[-1].lstrip() if out else ""
        continues = (
            body
            and previous
            and not body.startswith(BLOCK_STARTS)
            and not previous.startswith(("#", "|"))
        )
        if continues:
            out[-1] = f"{out[-1]} {body}"
        else:
            out.append(line)
    return "\n".join(out)


def render(numbers: dict, template: str = TEMPLATE.name) -> str:
    """The Markdown of ``template`` filled from ``numbers`` (see :func:`unwrap`)."""
    return unwrap(environment().get_template(template).render(**numbers))


def write_report(inputs: dict, figures: list, captions: list, out, numbers_out=None) -> dict:
    """Write ``REPLICATION.md`` (``out``) from ``inputs`` (keys of
    :data:`~.numbers.INPUTS`) and the figure PNGs with their caption files (same order); and,
    if ``numbers_out`` is given, the numbers it states. Nothing is written unless both are
    complete. Returns the numbers."""
    numbers = report_numbers.collect(inputs, figures, captions)
    text = render(numbers)
    if numbers_out is not None:
        catalog.REPLICATION_NUMBERS.write(numbers_out, numbers)
    catalog.REPLICATION.write(out, text)
    return numbers
