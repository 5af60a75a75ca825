"""A model is a system plus a variant (issue 26): the paper's models are read from
config/systems/paper.yaml (its key ``derived`` and its ``variants``), never listed in code.

Here: ``MODELS``, the schema's enums and a description's ``model_variants`` are one list, read
from the description; a copy of the repository whose paper.yaml names its derived equations
otherwise has that name everywhere (Params' rule, the schema, the command line's refusal).
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import yaml
from sandbox import ROOT, copy_repo

from brachistochrone.core import meanings
from brachistochrone.core.description import load
from brachistochrone.core.params import MODELS
from brachistochrone.settings import schema

PAPER = ROOT / "config" / "systems" / "paper.yaml"


def _enums(completed: dict) -> list:
    found = []
    for keys in schema.MODEL_KEYS:
        node = completed
        for key in keys:
            node = node[key]
        found.append(node["enum"])
    return found


def test_the_papers_models_are_its_descriptions():
    assert MODELS == meanings.models() == load(PAPER).model_variants
    assert MODELS == ("as_printed", "consistent")
    assert meanings.derived() == load(PAPER).derived == "consistent"


def test_the_schema_lists_no_model_and_is_filled_from_the_description():
    raw = yaml.safe_load((ROOT / schema.SCHEMA).read_text())
    assert "enum" not in raw["properties"]["model"]
    assert _enums(schema.complete(raw)) == [list(MODELS)] * len(schema.MODEL_KEYS)
    other = schema.complete(raw, ("offset-centre-derived", "b"))
    assert _enums(other) == [["b", "offset-centre-derived"]] * len(schema.MODEL_KEYS)


def test_the_schema_refuses_an_enum_of_its_own():
    raw = yaml.safe_load((ROOT / schema.SCHEMA).read_text())
    raw["properties"]["model"]["enum"] = ["as_printed"]
    with pytest.raises(schema.SchemaError, match=r"the schema's model states an enum"):
        schema.complete(raw)


PROBE = """
import json, subprocess, sys
from brachistochrone.core.params import MODELS, Params, ParameterError
from brachistochrone.settings.schema import load
try:
    Params(model="consistent")
    refused = None
except ParameterError as exc:
    refused = str(exc)
cli = subprocess.run([sys.executable, "-m", "brachistochrone", "solve", "90", "--model", "x"],
                     capture_output=True, text=True)
print(json.dumps({
    "models": list(MODELS),
    "enum": load("workflow/schemas/config.schema.yaml")["properties"]["model"]["enum"],
    "accepted": Params(model="corrected").model,
    "refused": refused,
    "cli": cli.stderr.strip().splitlines()[-1],
}))
"""


def test_a_paper_yaml_that_names_its_derived_equations_otherwise(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    paper = repo / "config" / "systems" / "paper.yaml"
    text = paper.read_text()
    assert "derived: consistent\n" in text
    paper.write_text(text.replace("derived: consistent\n", "derived: corrected\n"))
    env = {"PYTHONPATH": str(repo / "src"), "PATH": "/usr/bin:/bin"}
    proc = subprocess.run([sys.executable, "-c", PROBE], cwd=repo, env=env, capture_output=True,
                          text=True, timeout=300)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["models"] == out["enum"] == ["as_printed", "corrected"]
    assert out["accepted"] == "corrected"
    assert out["refused"] == (
        'model = "consistent" is not allowed; allowed: one of "as_printed", "corrected" '
        "(Model variant of eq. (18))"
    )
    assert "allowed: one of as_printed, corrected" in out["cli"]
