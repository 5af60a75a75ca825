"""Rules of ``workflow/rules/reports.smk``: the replication report and the erratum."""

from __future__ import annotations


def replication_report(*, figures, captions, report, numbers, **inputs) -> None:
    """Write ``REPLICATION.md`` and the numbers it states (``numbers``, JSON); fails on a
    missing number (``MissingNumber``) and then writes neither."""
    from ..reporting.rendering import write_report

    stated = write_report(inputs, list(figures), list(captions), report, numbers)
    cells, claims = stated["table1"]["verdicts"], stated["claims"]["verdicts"]
    print(
        f"{report}: from {len(inputs)} artifacts and {len(figures)} figures\n"
        f"{numbers}: the numbers it states\n"
        f"Table 1 cells: {', '.join(f'{n} {word}' for word, n in cells.items())}\n"
        f"claims: {', '.join(f'{n} {word}' for word, n in claims.items())}"
    )


def erratum(*, erratum, **inputs) -> None:
    """Write ``ERRATUM.md``: every departure of the printed text with the number deciding it."""
    from ..core import catalog
    from ..reporting import departures
    from ..reporting.rendering import render

    text = render(departures.collect(inputs), departures.TEMPLATE)
    catalog.ERRATUM.write(erratum, text)
    entries = [line[3:] for line in text.splitlines() if line.startswith("## ")]
    print(f"{erratum}: {len(entries)} departures of the printed text", *entries, sep="\n  ")
