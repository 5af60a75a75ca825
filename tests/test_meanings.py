"""What each of the paper's parameters means is written once, in config/systems/paper.yaml.

Its description, unit and sign are read by every place that speaks of a parameter: the rules
of ``Params`` and their rejections, the configuration's schema as it is read, the generated
config/config.yaml and config/README.md, the command line's ``--help`` and the map figures'
axis labels (:mod:`brachistochrone.core.meanings`). Here: none of those places holds a copy of
the words, each returns paper.yaml's, and a copy of the repository whose paper.yaml says
something else says it everywhere.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from dataclasses import fields

import pytest
import yaml
from sandbox import ROOT, copy_repo

from brachistochrone.__main__ import FIELDS
from brachistochrone.core import meanings
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import RULES, ParameterError, Params
from brachistochrone.reporting.map_figures import param_label
from brachistochrone.settings import docs, schema

PAPER = ROOT / "config" / "systems" / "paper.yaml"
#: paper.yaml's parameters as the file writes them, read here without the package.
WRITTEN = yaml.safe_load(PAPER.read_text())["parameters"]
#: The places that once held their own copy of the words, and must not again.
READERS = (
    "workflow/schemas/config.schema.yaml",
    "src/brachistochrone/core/params.py",
    "src/brachistochrone/core/defaults.py",
    "src/brachistochrone/__main__.py",
    "src/brachistochrone/reporting/map_figures.py",
    "src/brachistochrone/reporting/curve_figures.py",
    "src/brachistochrone/settings/validate.py",
    "src/brachistochrone/settings/schema.py",
)
#: The axis labels the map figures had when they were written by hand: the figures keep
#: their bytes only if the labels read from paper.yaml are these.
HAND_LABELS = {
    "M": "$M$ [kg]",
    "m0": "$m_0$ [kg]",
    "k": "$k$ [kg/s]",
    "v_r": "$v_r$ [m/s]",
    "R": "$R$ [m]",
    "g": "$g$ [m/s$^2$]",
    "a": "$a$ [m]",
    "q1_final_over_a": "$q_1(t_f)/a$",
    "q2_final": "$q_2(t_f)$ [m]",
    "q3_final_over_pi": r"$q_3(t_f)/\pi$",
    "E0": "$E_0$ [J]",
}


def words(text: str) -> str:
    return " ".join(str(text).split())


def clauses(name: str) -> list[str]:
    """The pieces of a description that a copy would repeat: what the parameter is (its first
    clause) and each remark (every sentence after the first)."""
    first, *remarks = sentences(WRITTEN[name]["description"])
    return [first.split(", ")[0], *remarks]


def sentences(text: str) -> list[str]:
    """A full stop, a space and a capital end a sentence (``eq. (40)`` does not)."""
    return [s.rstrip(".") for s in re.split(r"\.\s+(?=[A-Z])", words(text))]


def test_the_paper_parameters_are_the_fields_of_params():
    numeric = [f.name for f in fields(Params) if f.name != "model"]
    assert list(WRITTEN) == numeric == list(RULES) == list(FIELDS)
    assert meanings.PAPER_FILE == PAPER.resolve()
    assert (ROOT / DEFAULTS["system"]).resolve() == meanings.PAPER_FILE


@pytest.mark.parametrize("path", READERS)
def test_no_reader_holds_a_copy_of_the_words(path):
    text = words((ROOT / path).read_text()).lower()
    for name in WRITTEN:
        for piece in clauses(name):
            assert piece.lower() not in text, f"{path} repeats {name}'s {piece!r}"


def test_the_schema_states_a_type_only_for_each_paper_key():
    raw = yaml.safe_load((ROOT / schema.SCHEMA).read_text())
    for rule in RULES.values():
        section, key = rule.key.split(".")
        assert raw["properties"][section]["properties"][key] == {"type": "number"}, rule.key


def test_schema_refuses_a_second_copy_of_the_words():
    raw = yaml.safe_load((ROOT / schema.SCHEMA).read_text())
    raw["properties"]["params"]["properties"]["M"]["description"] = "Disk mass [kg]."
    with pytest.raises(schema.SchemaError, match=r"params\.M states description"):
        schema.complete(raw)


@pytest.mark.parametrize("name", list(WRITTEN))
def test_each_reader_returns_the_words_of_paper_yaml(name):
    entry = WRITTEN[name]
    first = sentences(entry["description"])[0]
    head, _, tail = first.partition(", ")
    shown = "-" if entry["unit"] == "1" else entry["unit"]
    phrase = f"{head} [{shown}]" + (f", {tail}" if tail else "")
    meaning = phrase[0].upper() + phrase[1:]
    bounds = {"positive": {"exclusiveMinimum": 0}, "nonnegative": {"minimum": 0}}
    assert RULES[name].meaning == meaning
    assert RULES[name].bounds == bounds.get(entry.get("sign"), {})
    assert FIELDS[name][:2] == (shown, phrase)
    node = docs.load_schema(ROOT)["properties"][RULES[name].key.split(".")[0]]["properties"]
    assert node[name]["description"].startswith(meaning + ".")
    for remark in clauses(name)[1:]:
        assert remark in node[name]["description"]
        assert remark in words((ROOT / docs.README).read_text())
    assert f"# {meaning}" in words((ROOT / docs.CONFIG).read_text())


def test_a_rejection_quotes_paper_yaml():
    with pytest.raises(ParameterError) as error:
        Params(M=-1)
    assert str(error.value) == (
        "params.M = -1 is not allowed; allowed: a number > 0 (Disk mass [kg], eq. (40))"
    )
    assert words(WRITTEN["M"]["description"]) == "disk mass, eq. (40)"


@pytest.mark.parametrize("name", list(HAND_LABELS))
def test_figure_labels_are_those_written_by_hand(name):
    assert param_label(name) == HAND_LABELS[name]


def test_a_missing_paper_yaml_is_one_line(tmp_path):
    with pytest.raises(meanings.MeaningError, match=r"none\.yaml is missing") as error:
        meanings.parameters(tmp_path / "none.yaml")
    assert "\n" not in str(error.value)


#: Run in a copy whose paper.yaml says other words, another unit and another sign: what each
#: reader says of M and v_r there.
PROBE = """
import json, subprocess, sys
from brachistochrone.core.params import RULES, Params, ParameterError
from brachistochrone.__main__ import FIELDS
from brachistochrone.reporting.map_figures import param_label
from brachistochrone.settings import docs
try:
    Params(v_r=0.0)
    rejected = ""
except ParameterError as error:
    rejected = str(error)
out = {
    "rule": RULES["M"].meaning,
    "field": FIELDS["M"][1],
    "label": param_label("M"),
    "rejected": rejected,
    "schema": docs.load_schema(".")["properties"]["params"]["properties"]["M"]["description"],
    "config": docs.config_yaml(),
    "help": subprocess.run([sys.executable, "-m", "brachistochrone", "solve", "--help"],
                           capture_output=True, text=True, check=True, cwd="/").stdout,
}
print(json.dumps(out))
"""


def test_a_changed_paper_yaml_changes_every_reader(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    paper = repo / "config" / "systems" / "paper.yaml"
    text = paper.read_text()
    old_m = 'M: {value: 20.0, unit: kg, description: "disk mass, eq. (40)", sign: positive}'
    new_m = old_m.replace("kg", "t").replace(
        "disk mass, eq. (40)", "mass of the ring, eq. (40). A remark."
    )
    assert old_m in text and "sign: nonnegative}" in text
    text = text.replace(old_m, new_m)
    text = text.replace('eqs. (2), (40)", sign: nonnegative}', 'eqs. (2), (40)", sign: positive}')
    paper.write_text(text)
    env = {"PYTHONPATH": str(repo / "src"), "PATH": "/usr/bin:/bin"}
    # Run from the copy's root (docs read the schema there), the CLI from elsewhere ("/").
    proc = subprocess.run([sys.executable, "-c", PROBE], cwd=repo, env=env, capture_output=True,
                          text=True, timeout=300)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["rule"] == "Mass of the ring [t], eq. (40)"
    assert out["field"] == "mass of the ring [t], eq. (40)"
    assert out["label"] == "$M$ [t]"
    assert out["rejected"].startswith("params.v_r = 0.0 is not allowed; allowed: a number > 0 (")
    assert out["schema"] == "Mass of the ring [t], eq. (40). A remark."
    assert "  M: 20.0               # Mass of the ring [t], eq. (40)\n" in out["config"]
    assert "mass of the ring [t], eq. (40), > 0" in words(out["help"])
    assert "disk mass" not in (out["config"] + out["help"]).lower()
