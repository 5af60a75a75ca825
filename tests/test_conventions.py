"""The repository's conventions (license, citation, changelog, ignored build folders, the
length of modules) and what an optional target says when its extra is not installed."""

from __future__ import annotations

import ast
import importlib.util
import re
import subprocess

import pytest
import yaml
from sandbox import ROOT

from brachistochrone import __version__
from brachistochrone.pipeline import direct


def test_license_is_bsd_3_clause():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License")
    assert "the brachistochrone replication authors" in text


#: The replicated paper's title, as the paper prints it.
PAPER_TITLE = "Realizing brachistochronic motion of a variable mass body by centrodes"


def test_citation_cites_this_version_and_the_paper():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0"
    assert cff["version"] == __version__
    assert cff["license"] == "BSD-3-Clause"
    (paper,) = cff["references"]
    assert paper["type"] == "article"
    assert paper["title"] == PAPER_TITLE
    assert paper["title"] in cff["title"]
    # what is not known of the paper is said plainly, never guessed
    assert "not known" in paper["authors"][0]["name"]


def tracked_text_files():
    names = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    for name in filter(None, (n.decode() for n in names)):
        try:
            yield name, (ROOT / name).read_text()
        except (UnicodeDecodeError, FileNotFoundError):
            continue


def test_no_file_names_a_path_outside_the_repository():
    """A relative path (``../x``) resolves inside the repository from the file that names it,
    and no file names an absolute path of this machine (the paper is cited by its title)."""
    outside = []
    for name, text in tracked_text_files():
        for match in re.finditer(r"(?<![\w./])((?:\.\./)+[\w][\w.-]*)", text):
            target = ((ROOT / name).parent / match.group(1)).resolve()
            if not target.is_relative_to(ROOT):
                outside.append(f"{name}: {match.group(1)}")
        for match in re.finditer(r"(?<![\w.])/(?:work|root|home)/[\w.-]+", text):
            outside.append(f"{name}: {match.group(0)}")
    assert not outside, "paths outside the repository:\n" + "\n".join(outside)


def test_changelog_has_this_version_and_unreleased():
    text = (ROOT / "CHANGELOG.md").read_text()
    assert "## [Unreleased]" in text
    assert f"## [{__version__}]" in text


@pytest.mark.parametrize("folder", ["build", "dist"])
def test_build_folders_are_ignored(folder):
    proc = subprocess.run(
        ["git", "check-ignore", "-q", f"{folder}/x"], cwd=ROOT, capture_output=True, check=False
    )
    assert proc.returncode == 0, f"{folder}/ is not git-ignored"


@pytest.mark.parametrize(
    ("task", "names"),
    [
        (direct.direct_solve, "case variant physical boundary record mesh"),
        (direct.direct_compare, "records extremals transversality codes solver comparison"),
        (direct.direct_multistart, "case variant chunk record trajectory multistart table"),
        (
            direct.direct_multistart_verdicts,
            "chunks extremals codes solver multistart_table verdicts",
        ),
    ],
)
def test_direct_without_casadi_says_how_to_install_it(task, names, monkeypatch):
    """One line naming `make direct` and the requirements file, instead of a traceback."""
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "casadi" else real(name, *a)
    )
    with pytest.raises(SystemExit) as exit_:
        task(**dict.fromkeys(names.split()))
    message = str(exit_.value.code)
    assert "\n" not in message
    assert "make direct" in message and "pip install -r requirements/direct.txt" in message


#: The house's module length (issue "One catalog"): a module longer says why in its docstring.
MODULE_LINES = 300


def test_every_long_module_says_why_in_its_docstring():
    """A module of the package, the workflow's scripts or the benchmarks over
    :data:`MODULE_LINES` lines gives its reason (its size, or "longer than") in its
    docstring; the C integrator is not Python and not held to it."""
    unexplained = []
    for path in (
        sorted(ROOT.glob("src/**/*.py"))
        + sorted(ROOT.glob("workflow/**/*.py"))
        + sorted(ROOT.glob("benchmarks/**/*.py"))
    ):
        text = path.read_text()
        if text.count("\n") <= MODULE_LINES:
            continue
        doc = ast.get_docstring(ast.parse(text)) or ""
        if not re.search(r"~\d{3} lines|longer than", " ".join(doc.split())):
            unexplained.append(f"{path.relative_to(ROOT)} ({text.count(chr(10))} lines)")
    assert not unexplained, "long modules without a reason in their docstring: " + ", ".join(
        unexplained
    )


#: Text files whose dotted ``brachistochrone.…`` names are checked (sources, docs, rules).
NAMED_SUFFIXES = (".py", ".md", ".smk", ".rst", ".j2", ".yaml", ".toml", ".cff", ".txt")


def test_every_dotted_name_of_the_package_exists():
    """A dotted name of the package written in a source, a docstring, a template, a generated
    file's header or a document names a module of the package or an attribute of one (the
    stale references of issue "One catalog": a module that moved leaves its old name behind)."""
    files = subprocess.run(
        ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    missing = set()
    for name in files:
        path = ROOT / name
        if not (path.suffix in NAMED_SUFFIXES or path.name in ("Snakefile", "Makefile")):
            continue
        for dotted in set(re.findall(r"\bbrachistochrone(?:\.[A-Za-z_]\w*)+", path.read_text())):
            if not _resolves(dotted):
                missing.add(f"{name}: {dotted}")
    assert not missing, "names of nothing in the package: " + ", ".join(sorted(missing))


def _resolves(dotted: str) -> bool:
    """Whether ``dotted`` is a module of the package or an attribute of one (a module that
    needs an extra that is not installed counts as there)."""
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ModuleNotFoundError as error:
            if not (error.name or "").startswith("brachistochrone"):
                return True
            continue
        for attr in parts[i:]:
            if not hasattr(obj, attr):
                return False
            obj = getattr(obj, attr)
        return True
    return False
