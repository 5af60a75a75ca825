"""The command line on a described system (issue 25): ``solve``/``critical --system FILE``,
``--set``, ``derive --system``, and the refusals, run as a user runs them (a subprocess)."""

from __future__ import annotations

import json

import pytest
from sandbox import ROOT, cli

from brachistochrone import Params, solve
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.description import load
from brachistochrone.solving.critical.energy import find_critical_energy
from brachistochrone.symbolic.compile import compile_model

PAPER = ROOT / "config/systems/paper.yaml"
KEYS = {"E0", "tf", "p_final", "success", "status", "message", "residuals", "nit", "nfev"}
PROG = "python -m brachistochrone: error: "

#: paper.yaml's derived equations are the consistent model's (symbolic/system.py), written in
#: another form by sympy, so their generated code differs in round-off only: t_f agrees to
#: ~1e-16 relative at 90 J (measured); 1e-11 is the issue's promise.
DERIVED_AGREEMENT_RTOL = 1e-11


def one_line(proc) -> str:
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    return lines[0]


@pytest.fixture(scope="module")
def consistent():
    return compile_model("consistent")


@pytest.fixture(scope="module")
def derived():
    """The first solve of paper.yaml in this session (derived and compiled where the cache
    has no entry yet)."""
    return cli("solve", "90", "--system", str(PAPER), "--points", "11")


def test_paper_yaml_solves_as_the_consistent_model(derived, consistent):
    assert derived.returncode == 0, derived.stderr
    out = json.loads(derived.stdout)
    assert set(out) == KEYS | {"params", "system", "backend"}
    desc = load(PAPER)
    assert out["system"] == {"name": "paper", "sha256": desc.sha256, "parameters": desc.values()}
    assert out["params"]["model"] == desc.derived == "consistent"
    reference = solve(90.0, Params(model="consistent"), compiled=consistent, n_points=11)
    assert out["success"] is True
    assert abs(out["tf"] - reference.tf) <= DERIVED_AGREEMENT_RTOL * reference.tf
    assert max(abs(r) for r in out["residuals"]) <= 1e-10


def test_as_printed_with_paper_yaml_is_todays_default_solve():
    """The variant as_printed of paper.yaml is the printed model at the same numbers: the
    same unknowns, residuals and counts as the default solve, to the last bit."""
    system = cli("solve", "90", "--system", str(PAPER), "--model", "as_printed", "--points", "3")
    today = cli("solve", "90", "--points", "3")
    assert system.returncode == today.returncode == 0, system.stderr + today.stderr
    a, b = json.loads(system.stdout), json.loads(today.stdout)
    for key in KEYS:
        assert a[key] == b[key], key


def test_set_is_a_parameter_value(consistent):
    proc = cli("solve", "90", "--system", str(PAPER), "--set", "k=0.2", "--points", "3")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["system"]["parameters"]["k"] == 0.2
    reference = solve(90.0, Params(model="consistent", k=0.2), compiled=consistent, n_points=3)
    assert abs(out["tf"] - reference.tf) <= DERIVED_AGREEMENT_RTOL * reference.tf


def test_critical_of_paper_yaml_is_the_consistent_models(consistent):
    proc = cli("critical", "--system", str(PAPER))
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["success"] is True and out["system"]["name"] == "paper"
    search = DEFAULTS["critical"]
    found = find_critical_energy(
        Params(model="consistent"), consistent, search["search_start"], search["growth"]
    )
    assert abs(out["E0c"] - found.E0c) <= DERIVED_AGREEMENT_RTOL * found.E0c


def test_derive_writes_the_documents_of_every_variant(derived, tmp_path):
    proc = cli("derive", "--system", str(PAPER), "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    written = json.loads(proc.stdout)["written"]
    assert set(written) == {"consistent", "as_printed"}  # paper.yaml's derived: consistent
    assert (
        (tmp_path / "consistent.md")
        .read_text()
        .startswith("# Derived singular-arc TPBVP, model `consistent`")
    )
    assert 'MODEL = "consistent"' in (tmp_path / "consistent.py").read_text()
    assert 'MODEL = "as_printed"' in (tmp_path / "as_printed.py").read_text()


def test_the_first_solve_of_a_new_system_says_it_derives(derived, tmp_path):
    """A new file (other bytes: another cache key) is derived once, and says so. (Its bytes
    name this session's folder, so each session derives it anew; the compiled library is
    paper.yaml's, whose C code is the same.)"""
    copy = tmp_path / "paper-copy.yaml"
    copy.write_text(PAPER.read_text() + f"# a copy in {tmp_path}\n")
    first = cli("solve", "90", "--system", str(copy), "--points", "3")
    assert first.returncode == 0, first.stderr
    assert "deriving and compiling the equations of system paper" in one_line(first)
    again = cli("solve", "90", "--system", str(copy), "--points", "3")
    assert again.returncode == 0 and again.stderr == ""
    assert json.loads(again.stdout)["tf"] == json.loads(first.stdout)["tf"]


def edited(tmp_path, old: str, new: str):
    text = PAPER.read_text()
    assert old in text
    path = tmp_path / "bad.yaml"
    path.write_text(text.replace(old, new, 1))
    return str(path)


BAD = [
    ("mass: m0 - k*t, v_rel: [-v_r, 0]", "mass: m0 - kk*t, v_rel: [-v_r, 0]", "'kk'"),
    (
        "mass: m0 - k*t, v_rel: [-v_r, 0]",
        "mass: \"__import__('os')\", v_rel: [-v_r, 0]",
        "points[0].mass",
    ),
    ("gravity: g\n", "", "the key gravity is missing"),
    ("at: [-R, 0]", "at: [-R, 0, 0]", "points[0].at"),
    ("inertia: M*R**2", "inertia: -M*R**2", "body.inertia"),
]


@pytest.mark.parametrize(("old", "new", "named"), BAD, ids=[b[2] for b in BAD])
def test_a_bad_description_is_one_line_and_runs_nothing(tmp_path, old, new, named):
    cache = tmp_path / "cache"
    proc = cli(
        "solve", "90", "--system", edited(tmp_path, old, new), BRACHISTOCHRONE_CACHE=str(cache)
    )
    assert proc.returncode == 2 and proc.stdout == ""
    line = one_line(proc)
    assert line.startswith(PROG + "--system bad.yaml: ") and named in line, line
    assert not cache.exists()  # nothing derived, nothing compiled


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--set", "zz=1"], "--set: paper: 'zz' is not a parameter; allowed: M, m0, k"),
        (["--set", "k=abc"], "argument --set: 'k=abc': 'abc' is not a number"),
        (
            ["--set", "M=-1"],
            "--set: parameters.M.value: -1.0 is not allowed; allowed: a number > 0",
        ),
        (["--M", "3"], "--M is not allowed with --system; allowed: --set NAME=VALUE"),
        (["--model", "derived"], '--model: model = "derived" is not allowed; allowed:'),
    ],
)
def test_bad_options_with_a_system_are_one_line(tmp_path, args, message):
    cache = tmp_path / "cache"
    proc = cli("solve", "90", "--system", str(PAPER), *args, BRACHISTOCHRONE_CACHE=str(cache))
    assert proc.returncode == 2 and proc.stdout == ""
    assert message in one_line(proc)
    assert not cache.exists()


@pytest.mark.parametrize("below", ["", "sub"])
def test_derive_refuses_an_out_that_cannot_be_a_folder(tmp_path, below):
    taken = tmp_path / "a-file"
    taken.write_text("not a folder")
    out = taken / below if below else taken
    cache = tmp_path / "cache"
    proc = cli(
        "derive", "--system", str(PAPER), "--out", str(out), BRACHISTOCHRONE_CACHE=str(cache)
    )
    assert proc.returncode == 2 and proc.stdout == ""
    assert one_line(proc).startswith(f"{PROG}--out {out}: ")
    assert taken.read_text() == "not a folder" and not cache.exists()  # nothing derived


def test_set_without_a_system_is_refused():
    proc = cli("solve", "90", "--set", "k=1")
    assert proc.returncode == 2
    assert "--set is not allowed without --system" in one_line(proc)


def test_paper_yaml_keeps_todays_refusal_of_a_mass_that_runs_out(tmp_path):
    proc = cli(
        "solve", "10", "--system", str(PAPER), "--set", "m0=0.1", "--set", "k=5",
        BRACHISTOCHRONE_CACHE=str(tmp_path / "cache"),
    )  # fmt: skip
    assert proc.returncode == 1 and json.loads(proc.stdout)["status"] == 4
    assert one_line(proc) == (
        PROG + "E0 = 10.0 is not allowed; allowed: a number >= 2.78e+04 with params.m0 = 0.1 "
        "and params.k = 5 (no motion: the points' mass m0 - k t runs out at t = m0/k = 0.02 s, "
        "before the fastest possible arrival (>= 0.322 s at E0 = 10 J))"
    )
    assert not (tmp_path / "cache").exists()


def test_an_energy_below_the_starts_potential_is_refused_before_compiling(tmp_path):
    """offset-centre.yaml: B sits R above C, so Pi(q0) = g m_B R = 24.5166 J (eq. 12)."""
    system = ROOT / "config/systems/offset-centre.yaml"
    proc = cli("solve", "20", "--system", str(system), BRACHISTOCHRONE_CACHE=str(tmp_path / "c"))
    assert proc.returncode == 1
    out = json.loads(proc.stdout)
    assert out["status"] == 4 and out["system"]["name"] == "offset-centre"
    assert "E0 ≤ Π(q0) = 24.5166 J" in one_line(proc)
    assert not (tmp_path / "c").exists()


def test_a_point_spent_at_the_start_is_refused_before_compiling(tmp_path):
    text = (ROOT / "config/systems/uniform-exponential.yaml").read_text()
    old = "{name: A, at: [-R, 0], mass: m0*exp(-t/tau),"
    assert old in text
    path = tmp_path / "spent.yaml"
    path.write_text(text.replace(old, "{name: A, at: [-R, 0], mass: m0*exp(-t/tau) - m0,"))
    proc = cli("solve", "90", "--system", str(path), BRACHISTOCHRONE_CACHE=str(tmp_path / "c"))
    assert proc.returncode == 1 and json.loads(proc.stdout)["status"] == 4
    assert "point A's mass runs out at t = 0 s" in one_line(proc)
    assert not (tmp_path / "c").exists()


def test_critical_of_a_point_spent_at_the_start_is_refused_before_compiling(tmp_path):
    text = (ROOT / "config/systems/uniform-exponential.yaml").read_text()
    path = tmp_path / "spent.yaml"
    path.write_text(text.replace("mass: m0*exp(-t/tau),", "mass: m0*exp(-t/tau) - m0,", 1))
    proc = cli("critical", "--system", str(path), BRACHISTOCHRONE_CACHE=str(tmp_path / "c"))
    assert proc.returncode == 1 and json.loads(proc.stdout)["success"] is False
    assert one_line(proc) == PROG + "no motion at any energy: point A's mass runs out at t = 0 s"
    assert not (tmp_path / "c").exists()


@pytest.mark.parametrize("command", [["critical"], ["derive"]])
def test_every_command_refuses_a_bad_description_alike(tmp_path, command):
    cache = tmp_path / "cache"
    bad = edited(tmp_path, *BAD[0][:2])
    proc = cli(*command, "--system", bad, BRACHISTOCHRONE_CACHE=str(cache))
    assert proc.returncode == 2 and proc.stdout == ""
    assert one_line(proc).startswith(PROG + "--system bad.yaml: points[0].mass: ")
    assert "'kk'" in proc.stderr and not cache.exists()
