"""The kinds of artifact layout, each with its one checked reader and its one writer.

Every artifact of the pipeline is of one of these kinds (:mod:`.catalog` gives each artifact
its layout):

* :class:`NumericTable`: a CSV of numbers with a header line, read as ``name -> array``;
* :class:`RowTable`: a CSV of typed cells (text, numbers, verdict words, flags), read as rows;
  :class:`MapTable`, one whose header names the parameters it varies;
* :class:`Record`: a JSON object with typed keys;
* :class:`TextFile` (generated code, Markdown, LaTeX) and :class:`Figure` (PDF, PNG).

Writing is deterministic, so that the same data gives the same bytes: a float cell is written
with ``repr`` (its shortest round-trip form, ``nan`` and ``inf`` included), JSON keys are sorted
with an indent of 2, every line ends in ``\\n``.

Reading checks the file whole and raises :class:`ArtifactError` naming the file, the problem
and the remedy, never a traceback of the parser: a table has exactly its columns, every row
its cells, each cell parses to its column's kind, its first column rises where it must; a
record is an object with its keys of their types.

The NaN rule, one for every kind. A value that does not exist (a time that never comes, NaN)
or is unbounded (a friction coefficient where the normal reaction vanishes, infinity) is
allowed only where the layout says so: in a table column declared ``nan`` (a CSV cell ``nan``)
or ``infinite`` (``inf``); in a record key declared ``nullable``, where it is stored as JSON
``null`` (JSON has no NaN) and read back as ``None``. Anywhere else a non-finite number is
refused by the writer (``ValueError``) and by the reader (:class:`ArtifactError`).

Standard library only at import (the workflow's parse imports the catalog), numpy when a
numeric table is read.

One module for every layout, since they share one NaN rule, one cell format and one error type;
hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from . import verdicts

#: What to do about an artifact that its job's integrity record says is not what the job
#: wrote (:func:`brachistochrone.core.catalog.Artifact.read` says so only then).
REMEDY = (
    "it is not what its rule wrote: a plain rerun (snakemake -j2) makes it anew, "
    "and `make verify` lists every damaged artifact"
)
#: The remedy for an artifact that no job recorded: it can have been made or changed by hand.
UNRECORDED_REMEDY = (
    "no job of this workflow recorded it: a plain rerun (snakemake -j2) makes it anew if its "
    "rule's outputs are missing or older than its inputs; delete it to have it made again"
)


class ArtifactError(ValueError):
    """A stored artifact is damaged or not of its layout; the message names the file, the
    problem and the remedy."""

    def __init__(self, path, problem: str, remedy: str = REMEDY):
        self.path, self.problem, self.remedy = str(path), problem, remedy
        super().__init__(f"{path}: {problem}; {remedy}" if remedy else f"{path}: {problem}")

    def with_remedy(self, remedy: str) -> ArtifactError:
        """The same problem with another remedy (``""``: the problem alone)."""
        return ArtifactError(self.path, self.problem, remedy)


def _text(path) -> str:
    try:
        return Path(path).read_text()
    except OSError as exc:
        raise ArtifactError(path, f"cannot be read ({exc.strerror})") from exc
    except UnicodeDecodeError as exc:
        raise ArtifactError(path, "is not text") from exc


def _write_text(path, text: str) -> None:
    Path(path).write_text(text)


# -- tables --------------------------------------------------------------------------------------


def cell(value) -> str:
    """A CSV cell: floats by ``repr`` (exact and deterministic), anything else by ``str``."""
    if isinstance(value, float):
        return repr(float(value))
    if type(value).__module__ == "numpy":
        import numpy as np

        if isinstance(value, np.floating):
            return repr(float(value))
    return str(value)


def _table_lines(columns, rows) -> str:
    lines = [",".join(columns)]
    lines += [",".join(cell(v) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def _quoted_lines(columns, rows) -> str:
    """CSV by the csv module: a text cell holding a comma or a quote is quoted, every other
    cell is written as :func:`_table_lines` writes it."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([cell(v) for v in row] for row in rows)
    return out.getvalue()


def _split(path, columns, quoted: bool = False, rowless: bool = False) -> list[list[str]]:
    """The cells of a CSV with exactly ``columns`` as its header, checked line by line
    (``quoted``: by the csv module, for text cells that may hold commas; ``rowless``: a header
    without rows is a valid table)."""
    text = _text(path)
    if quoted:
        try:
            lines = list(csv.reader(io.StringIO(text)))
        except csv.Error as exc:
            raise ArtifactError(path, f"is not CSV ({exc})") from exc
    else:
        lines = [line.split(",") for line in text.splitlines()]
    if not lines:
        raise ArtifactError(path, "is empty")
    names = tuple(lines[0])
    if names != tuple(columns):
        raise ArtifactError(
            path, f"has the columns {', '.join(names)}; expected {', '.join(columns)}"
        )
    rows = []
    for i, cells in enumerate(lines[1:], start=2):
        if len(cells) != len(names):
            raise ArtifactError(path, f"line {i} has {len(cells)} values, expected {len(names)}")
        rows.append(cells)
    if not rows and not rowless:
        raise ArtifactError(path, "has no data rows")
    return rows


@dataclass(frozen=True)
class NumericTable:
    """A CSV of numbers, one column per name, read as ``name -> numpy array``.

    ``infinite``: the columns where ``inf`` is allowed (an unbounded friction coefficient);
    ``rising``: the first column (the time, or the energy) rises strictly.
    """

    columns: tuple
    infinite: tuple = ()
    rising: bool = True
    #: Where the columns of a system's points stand, if the table has them: ``x_<name>,
    #: y_<name>`` for each point of the description, in its order, between
    #: ``columns[:points_at]`` and ``columns[points_at:]`` (the paper's disk: ``x_A, y_A,
    #: x_B, y_B``). ``None``: the table has exactly :attr:`columns`.
    points_at: int | None = None

    def columns_for(self, names) -> tuple:
        """The columns a table with the header ``names`` must have: :attr:`columns`, with the
        points' pairs where :attr:`points_at` says (those of ``names`` where they are pairs
        of point names, else none, so that a wrong header is named against the fixed ones)."""
        if self.points_at is None:
            return self.columns
        names = tuple(names)
        head, tail = self.columns[: self.points_at], self.columns[self.points_at :]
        middle = names[len(head) : len(names) - len(tail)]
        pairs = len(middle) % 2 == 0 and all(
            x.startswith("x_") and len(x) > 2 and y == "y_" + x[2:] and x[2:] not in self.columns
            for x, y in zip(middle[::2], middle[1::2], strict=True)
        )
        fits = names[: len(head)] == head and names[len(names) - len(tail) :] == tail
        return head + middle + tail if pairs and fits else self.columns

    def write(self, path, columns: dict) -> None:
        """``columns`` (name -> equal-length sequences, exactly :attr:`columns`) as CSV."""
        names = self.columns_for(columns)
        if tuple(columns) != names:
            raise ValueError(f"{path}: columns {tuple(columns)}, expected {names}")
        self.write_rows(path, zip(*(columns[n] for n in names), strict=True), names)

    def write_rows(self, path, rows, names=None) -> None:
        """Rows (sequences in the order of :attr:`columns`, or of ``names`` where the table
        has points; or dicts) as CSV, checked by the NaN rule."""
        names = self.columns if names is None else tuple(names)
        rows = [[r[c] for c in names] if isinstance(r, dict) else list(r) for r in rows]
        for row in rows:
            for name, value in zip(names, row, strict=True):
                if not math.isfinite(value) and not (name in self.infinite and math.isinf(value)):
                    raise ValueError(f"{path}: {name} = {value!r} is not allowed in this table")
        _write_text(path, _table_lines(names, rows))

    def read(self, path) -> dict:
        """``name -> array``, checked whole (columns, numbers, the NaN rule, rising)."""
        import numpy as np

        names = self.columns
        if self.points_at is not None:
            header = _text(path).split("\n", 1)[0]
            names = self.columns_for(header.split(","))
        rows = _split(path, names)
        data = np.empty((len(rows), len(names)))
        for i, cells in enumerate(rows):
            try:
                data[i] = [float(c) for c in cells]
            except ValueError as exc:
                raise ArtifactError(path, f"line {i + 2} is not numeric ({exc})") from exc
        for j, name in enumerate(names):
            column = data[:, j]
            bad = np.isnan(column) | (np.isinf(column) & (name not in self.infinite))
            if bad.any():
                i = int(np.argmax(bad))
                raise ArtifactError(path, f"line {i + 2}: {name} = {column[i]!r} is not finite")
        if self.rising and data.shape[0] > 1 and not np.all(np.diff(data[:, 0]) > 0):
            i = int(np.argmax(np.diff(data[:, 0]) <= 0))
            raise ArtifactError(path, f"{names[0]} does not rise at line {i + 3}")
        return dict(zip(names, data.T, strict=True))


#: The kinds of cell of a :class:`RowTable` column.
TEXT, NUMBER, INTEGER, VERDICT, FLAG = "text", "number", "integer", "verdict", "flag"
#: How a flag is written (``str`` of a Python bool) and read back.
FLAGS = {"True": True, "False": False}


class Rows(list):
    """The typed rows of a :class:`RowTable` (dicts), with the file they were read from."""

    def __init__(self, path, rows):
        super().__init__(rows)
        self.path = str(path)

    def where(self, **match) -> list[dict]:
        """The rows whose cells equal ``match``; :class:`ArtifactError` if there is none."""
        found = [r for r in self if all(r[k] == v for k, v in match.items())]
        if not found:
            raise ArtifactError(self.path, f"has no row with {match}", remedy="")
        return found

    def one(self, **match) -> dict:
        return self.where(**match)[0]

    def column(self, name: str) -> list:
        return [r[name] for r in self]


@dataclass(frozen=True)
class RowTable:
    """A CSV of typed cells, read as :class:`Rows` of ``name -> value`` dicts.

    ``kinds``: the kind of each column that is not :data:`NUMBER` (:data:`TEXT`,
    :data:`INTEGER`, :data:`VERDICT` for the words of :mod:`.verdicts`, :data:`FLAG`);
    ``nan``: the number columns where ``nan`` is allowed (a value that does not exist);
    ``infinite``: those where ``inf`` is (a change from nothing); ``empty``: the text columns
    that may be empty; ``rowless``: the table may hold its header alone (a check that had
    nothing to compare, such as Table 1's comparison when no configured energy is a printed
    row), which its readers report as not evaluated.
    """

    columns: tuple
    kinds: dict = field(default_factory=dict)
    nan: tuple = ()
    infinite: tuple = ()
    empty: tuple = ()
    rowless: bool = False

    def _allowed(self, name: str, value: float) -> bool:
        return math.isfinite(value) or (
            (name in self.nan and math.isnan(value))
            or (name in self.infinite and math.isinf(value))
        )

    def kind(self, name: str) -> str:
        return self.kinds.get(name, NUMBER)

    def write_rows(self, path, rows) -> None:
        """Rows (sequences in the order of :attr:`columns`, or dicts) as CSV."""
        rows = [[r[c] for c in self.columns] if isinstance(r, dict) else list(r) for r in rows]
        for row in rows:
            for name, value in zip(self.columns, row, strict=True):
                if isinstance(value, float) and not self._allowed(name, value):
                    raise ValueError(f"{path}: {name} = {value!r} is not allowed in this table")
        _write_text(path, _quoted_lines(self.columns, rows))

    write = write_rows

    def read(self, path) -> Rows:
        rows = []
        cells_of = _split(path, self.columns, quoted=True, rowless=self.rowless)
        for i, cells in enumerate(cells_of, start=2):
            rows.append(
                {
                    name: self._parse(path, i, name, c)
                    for name, c in zip(self.columns, cells, strict=True)
                }
            )
        return Rows(path, rows)

    def _parse(self, path, line: int, name: str, text: str):
        kind = self.kind(name)
        if text == "" and not (kind == TEXT and name in self.empty):
            raise ArtifactError(path, f"line {line}: {name} is empty")
        if kind == TEXT:
            return text
        if kind == VERDICT:
            try:
                return verdicts.check(text, f"line {line}: {name}")
            except ValueError as exc:
                raise ArtifactError(path, str(exc)) from None
        if kind == FLAG:
            if text not in FLAGS:
                raise ArtifactError(path, f"line {line}: {name} = {text!r} is not True or False")
            return FLAGS[text]
        try:
            value = float(text)
        except ValueError:
            raise ArtifactError(path, f"line {line}: {name} = {text!r} is not a number") from None
        if not self._allowed(name, value):
            raise ArtifactError(path, f"line {line}: {name} = {text} is not finite")
        if kind == INTEGER:
            if value != int(value):
                raise ArtifactError(path, f"line {line}: {name} = {text} is not an integer")
            return int(value)
        return value


#: The name of a parameter a map varies: a word, as a system's description names it.
PARAMETER_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")


@dataclass(frozen=True)
class MapTable:
    """A :class:`RowTable` over one or two varied parameters that its header names.

    The columns are ``lead``, then one or two parameters (the map's axes, in the map's order:
    the names of the run's system's parameters, which the configuration checks; here, two
    different words, :data:`PARAMETER_NAME`, that are no other column of the layout), then one
    of ``tails`` (what the map shows). ``kinds``, ``nan`` and ``empty`` are those of
    :class:`RowTable`, for every column a map may have.
    """

    lead: tuple
    tails: tuple
    kinds: dict = field(default_factory=dict)
    nan: tuple = ()
    empty: tuple = ()

    def table(self, columns) -> RowTable:
        """The :class:`RowTable` of a map with ``columns``; ``ValueError`` if they are not
        those of a map of this layout."""
        columns, n = tuple(columns), len(self.lead)
        varied = columns[n : len(columns) - len(self._tail(columns))]
        if columns[:n] != self.lead or not 1 <= len(varied) <= 2:
            raise ValueError(f"not the columns of a map: {', '.join(columns)}")
        own = {*self.lead, *(c for tail in self.tails for c in tail)}
        if len(set(varied)) != len(varied) or any(
            not PARAMETER_NAME.fullmatch(v) or v in own for v in varied
        ):
            raise ValueError(
                f"a map varies one or two different parameters (words, none of "
                f"{', '.join(sorted(own))}); found {', '.join(varied)}"
            )
        return RowTable(columns, kinds=self.kinds, nan=self.nan, empty=self.empty)

    def _tail(self, columns) -> tuple:
        for tail in self.tails:
            if columns[len(columns) - len(tail) :] == tail:
                return tail
        allowed = " or ".join(", ".join(t) for t in self.tails)
        raise ValueError(f"a map's last columns are {allowed}; found {', '.join(columns)}")

    def columns(self, varied, tail: int) -> tuple:
        """The columns of a map varying ``varied`` that shows ``tails[tail]``."""
        return self.lead + tuple(varied) + self.tails[tail]

    def write_rows(self, path, rows, columns=None) -> None:
        """Dict rows as CSV with ``columns`` (:meth:`columns`; by default the keys of the first
        row, in their order)."""
        rows = list(rows)
        if columns is None:
            if not rows:
                raise ValueError(f"{path}: a map without rows names no columns")
            columns = tuple(rows[0])
        self.table(columns).write_rows(path, rows)

    def read(self, path) -> Rows:
        text = _text(path)
        header = next(csv.reader(io.StringIO(text)), None)
        if not header:
            raise ArtifactError(path, "is empty")
        try:
            table = self.table(header)
        except ValueError as exc:
            raise ArtifactError(path, str(exc)) from None
        return table.read(path)


# -- records ---------------------------------------------------------------------------------------

_NUMBER = (int, float)
#: The JSON types of record keys, by name.
TYPES = {"number": _NUMBER, "int": (int,), "text": (str,), "flag": (bool,)}
TYPES.update(list=(list,), object=(dict,))


@dataclass(frozen=True)
class Record:
    """A JSON object: ``keys`` maps each required key to its type (a name of :data:`TYPES`);
    ``nullable`` keys may hold ``null`` (a non-finite number, by the NaN rule). Other keys are
    allowed (a record may carry more than its layout requires)."""

    keys: dict
    nullable: tuple = ()

    def write(self, path, data: dict) -> None:
        """Sorted keys, indent 2, final newline; non-finite numbers by the NaN rule."""
        clean = {}
        for key, value in data.items():
            if isinstance(value, float) and not math.isfinite(value):
                if key not in self.nullable:
                    raise ValueError(f"{path}: {key} = {value!r} is not allowed in this record")
                value = None
            clean[key] = value
        text = json.dumps(clean, indent=2, sort_keys=True, allow_nan=False)
        _write_text(path, text + "\n")

    def read(self, path) -> dict:
        try:
            data = json.loads(_text(path))
        except ValueError as exc:
            if isinstance(exc, ArtifactError):
                raise
            raise ArtifactError(path, f"is not valid JSON ({exc})") from exc
        if not isinstance(data, dict):
            raise ArtifactError(path, f"holds a {type(data).__name__}, not a JSON object")
        for key, kind in self.keys.items():
            if key not in data:
                raise ArtifactError(path, f"has no key {key!r}")
            value, types = data[key], TYPES[kind]
            if value is None and key in self.nullable:
                continue
            if (
                value is None
                or isinstance(value, bool) != (bool in types)
                or not isinstance(value, types)
            ):
                names = " or ".join(t.__name__ for t in types)
                raise ArtifactError(path, f"key {key!r} holds {value!r}, not a {names}")
        return data


# -- text and figures ------------------------------------------------------------------------------


@dataclass(frozen=True)
class TextFile:
    """A text file (generated code, Markdown, LaTeX, a manifest), written and read whole."""

    def write(self, path, text: str) -> None:
        _write_text(path, text)

    def read(self, path) -> str:
        text = _text(path)
        if not text:
            raise ArtifactError(path, "is empty")
        return text


@dataclass(frozen=True)
class Figure:
    """A figure file (PDF or PNG), written by :mod:`brachistochrone.reporting.plotting`; its
    reader checks that it exists and is not empty."""

    def read(self, path) -> bytes:
        try:
            data = Path(path).read_bytes()
        except OSError as exc:
            raise ArtifactError(path, f"cannot be read ({exc.strerror})") from exc
        if not data:
            raise ArtifactError(path, "is empty")
        return data
