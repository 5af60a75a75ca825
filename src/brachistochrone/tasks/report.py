"""Task of rule ``replication_report``: REPLICATION.md from the results."""

from __future__ import annotations

from ..replication_report import write_report


def report_task(inputs: dict, figures, captions, md_out) -> None:
    """Write the report; raises :class:`~..replication_report.MissingNumber` on a gap."""
    write_report(inputs, list(figures), list(captions), md_out)
