"""ERRATUM.md entries 9-11, what the derivation shows (issue 26): eq. (4) is a thin ring, the
a_ij' of eqs. (7), (17) is the partial derivative, eq. (37) holds only without R^2.

Each entry is rendered from the record ``derivation_facts.json`` (synthetic records here, in
the style of tests/test_report.py: a formula or number changed in the record is changed in the
erratum), and that record is made by rule derivation_facts from the derivation itself,
checked against an independent formula and against the derivation's documents.
"""

from __future__ import annotations

import math

import pytest
import test_report
from sandbox import ROOT
from test_report import _flat

from brachistochrone.core import catalog
from brachistochrone.core.description import load
from brachistochrone.core.layouts import ArtifactError
from brachistochrone.core.state import REDUCED
from brachistochrone.pipeline.derive import derivation_facts
from brachistochrone.reporting import departures
from brachistochrone.reporting.rendering import render
from brachistochrone.symbolic.compile import derived, derived_system

PAPER = ROOT / "config" / "systems" / "paper.yaml"

#: A record of rule derivation_facts, with formulas and numbers no run makes (so that what
#: the erratum prints can only come from it).
FACTS = dict(
    solution="r/variants/consistent/cases/E0=10/solution.json",
    trajectory="r/variants/consistent/cases/E0=10/trajectory.csv",
    documents={"as_printed": "r/derivation/derivation.md", "consistent": "r/v/derivation.md"},
    case="10", E0=10.0, p_final=[0.25, 0.75, 0.5], R=0.5, lambda3_solution=0.123457,
    reduces_at_unit_R=True, inertia="M*R**2", body_mass="M", inertia_ratio=1.0,
    uniform_disk_ratio=0.5, a33="M*R**2 + 2*R**2*(-k*q4 + m0)", a33_ratio=1.0,
    total_mass="M - 2*k*q4 + 2*m0", metric_dt="[[-2*k, 0, 0], [0, -2*k, 0], [0, 0, -7*R**2*k]]",
    metric_dq_nonzero=0, metric_dq_count=27,
    lambda3_final_as_printed="p3/(p1**2 + p2**2 + p3**2)",
    lambda3_final_consistent="R**2*p3/(R**2*p3**2 + p1**2 + p2**2 + 11)",
    lambda3_at_case_as_printed=0.571429, lambda3_at_case_consistent=0.123456,
)  # fmt: skip


@pytest.fixture
def report_inputs(tmp_path):
    """The report's synthetic inputs (tests/test_report.py), which the erratum reads too."""
    return test_report.inputs.__wrapped__(tmp_path)


def _table1(path) -> str:
    columns = {c: [250.25] if c == "E0" else [0.5] for c in catalog.TABLE1_COLUMNS}
    catalog.TABLE1.write(path, columns)
    return str(path)


def _erratum(inputs, tmp_path, **changes) -> str:
    files, _figures, _captions = inputs
    facts = tmp_path / "derivation_facts.json"
    catalog.DERIVATION_FACTS.write(facts, {**FACTS, **changes})
    files = dict(files, corrected_table1=_table1(tmp_path / "t1c.csv"), derivation_facts=facts)
    return _flat(render(departures.collect(files), departures.TEMPLATE))


def _entry(text: str, number: int) -> str:
    return text.split(f"## {number}. ")[1].split(" ## ")[0]


def test_each_entry_states_the_record(report_inputs, tmp_path):
    text = _erratum(report_inputs, tmp_path)
    ring, partial, eq37 = (_entry(text, n) for n in (9, 10, 11))
    assert "I_C = M R^2, I_C / (M R^2) = 1.00" in ring and "= 0.50" in ring
    assert "a_33 = M R^2 + 2 R^2 (-k q4 + m0)" in ring and "(a_33 / (m R^2) = 1.00)" in ring
    assert "0 of the 27 da_ij/dq^k are not zero" in partial
    assert "the two readings agree there" in partial
    assert "[0, 0, -7 R^2 k]]" in partial  # the record's, not the paper's -2 R^2 k
    assert "lambda3(t_f) = p3/(p1^2 + p2^2 + p3^2) (eq. 37)" in eq37
    assert "R^2 p3/(R^2 p3^2 + p1^2 + p2^2 + 11)" in eq37
    assert "only where R^2 is 1" in eq37
    assert "p1 = 0.25 m/s, p2 = 0.75 m/s, p3 = 0.5 rad/s" in eq37
    assert "gives 0.123456, the lambda3 at which that extremal ends (0.123457)" in eq37
    assert "as printed gives 0.571429, 4.63 times as much" in eq37
    assert "r/v/derivation.md" in eq37 and "E0=10/trajectory.csv" in eq37
    assert text.count("## ") == 11  # entries 1-8 are still there, unnumbered anew


def test_a_metric_in_q_says_the_readings_differ(report_inputs, tmp_path):
    partial = _entry(_erratum(report_inputs, tmp_path, metric_dq_nonzero=2), 10)
    assert "2 of the 27" in partial and "the two readings differ there" in partial
    assert "agree there" not in partial


def test_a_condition_that_is_not_37_at_unit_R_says_nothing_of_it(report_inputs, tmp_path):
    eq37 = _entry(_erratum(report_inputs, tmp_path, reduces_at_unit_R=False), 11)
    assert "only where R^2 is 1" not in eq37


def test_a_record_without_its_number_is_refused(report_inputs, tmp_path):
    files, _figures, _captions = report_inputs
    facts = tmp_path / "derivation_facts.json"
    catalog.DERIVATION_FACTS.write(facts, {k: v for k, v in FACTS.items() if k != "inertia_ratio"})
    files = dict(files, corrected_table1=_table1(tmp_path / "t1c.csv"), derivation_facts=facts)
    with pytest.raises(ArtifactError, match="inertia_ratio"):
        departures.collect(files)


# -- the record, from the derivation --------------------------------------------------------


@pytest.fixture(scope="module")
def documents(tmp_path_factory):
    """The derivation documents of both models, as rule derive writes them."""
    folder = tmp_path_factory.mktemp("derivation")
    printed, consistent = folder / "printed.md", folder / "consistent.md"
    printed.write_text(derived("as_printed").document)
    consistent.write_text(derived_system(load(PAPER), "consistent").document)
    return [str(printed), str(consistent)]


def _case(tmp_path, p_final, lambda3_final=0.2):
    """A solution record of the model consistent at ``p_final`` and its trajectory ending at
    ``lambda3_final``."""
    kinds = {"number": 0.0, "int": 0, "text": "", "flag": True, "list": [], "object": {}}
    record = {key: kinds[kind] for key, kind in catalog.SOLUTION.layout.keys.items()}
    params = {"M": 20.0, "R": 0.5, "a": 1.0, "g": 9.80665, "k": 0.4, "m0": 10.0}
    params.update(v_r=10.0, q1_final_over_a=0.7, q2_final=0.0, q3_final_over_pi=0.5)
    record.update(case="10", E0=10.0, tf=0.67, p_final=p_final)
    record.update(params={**params, "model": "consistent"})
    solution, trajectory = tmp_path / "solution.json", tmp_path / "trajectory.csv"
    catalog.SOLUTION.write(solution, record)
    columns = {"t": [0.0, 0.67], **{c: [0.0, 1.0] for c in REDUCED}}
    columns.update(lambda3=[0.1, lambda3_final])
    catalog.TRAJECTORY.write(trajectory, columns)
    return str(solution), str(trajectory)


def test_the_record_is_the_derivation_s(documents, tmp_path):
    p1, p2, p3 = p_final = [0.17, 0.77, 0.39]
    solution, trajectory = _case(tmp_path, p_final)
    out = tmp_path / "facts.json"
    derivation_facts(
        system=str(PAPER), documents=documents, solution=solution, trajectory=trajectory, facts=out
    )
    facts = catalog.DERIVATION_FACTS.read(out)
    R = 0.5
    # eq. (37) from H(t_f) = 0 with the kinetic energy (4), written out here independently
    rel = 1e-14  # a rational function evaluated in double precision
    assert math.isclose(
        facts["lambda3_at_case_consistent"], R**2 * p3 / (p1**2 + p2**2 + R**2 * p3**2), rel_tol=rel
    )
    printed = p3 / (p1**2 + p2**2 + p3**2)
    assert math.isclose(facts["lambda3_at_case_as_printed"], printed, rel_tol=rel)
    assert facts["reduces_at_unit_R"] is True
    assert facts["inertia_ratio"] == 1.0 and facts["uniform_disk_ratio"] == 0.5
    assert facts["a33_ratio"] == 1.0 and facts["metric_dq_nonzero"] == 0
    assert facts["lambda3_solution"] == 0.2 and facts["case"] == "10"
    assert set(facts["documents"]) == {"as_printed", "consistent"}


def test_a_document_that_shows_another_eq_37_is_refused(documents, tmp_path):
    solution, trajectory = _case(tmp_path, [0.17, 0.77, 0.39])
    printed, consistent = documents
    other = tmp_path / "other.md"
    text = open(consistent).read().replace("R^{2} p_{3}}{", "p_{3}}{", 1)
    other.write_text(text)
    with pytest.raises(ValueError, match="its eq. \\(37\\) is not"):
        derivation_facts(
            system=str(PAPER), documents=[printed, str(other)], solution=solution,
            trajectory=trajectory, facts=tmp_path / "facts.json",
        )  # fmt: skip
