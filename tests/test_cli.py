"""The command line ``python -m brachistochrone``, run as a user runs it (a subprocess)."""

from __future__ import annotations

import dataclasses
import json

import pytest
from sandbox import ROOT, cli, seed_derivations
from shared_tolerances import BACKEND_AGREEMENT_TOL

from brachistochrone import Params, __version__, solve
from brachistochrone.__main__ import FIELDS
from brachistochrone.settings.schema import load as load_schema

KEYS = {"E0", "tf", "p_final", "success", "status", "message", "residuals", "nit", "nfev"}


@pytest.fixture(scope="module")
def solved():
    return cli("solve", "90", "--k", "0.2", "--points", "11")


def test_solve_prints_the_result_as_json(solved, compiled):
    assert solved.returncode == 0, solved.stderr
    out = json.loads(solved.stdout)
    assert set(out) == KEYS | {"params", "backend"}
    assert out["success"] is True and out["status"] == 0 and out["E0"] == 90.0
    assert out["params"] == dataclasses.asdict(Params(k=0.2))
    assert out["backend"] == "native"
    reference = solve(90.0, Params(k=0.2), compiled=compiled, n_points=11)
    assert abs(out["tf"] - reference.tf) <= BACKEND_AGREEMENT_TOL
    assert max(abs(r) for r in out["residuals"]) <= 1e-10
    assert solved.stderr == ""


def test_help_names_every_parameter_with_its_unit():
    proc = cli("solve", "--help")
    assert proc.returncode == 0
    for field in dataclasses.fields(Params):
        assert f"--{field.name}" in proc.stdout, field.name
    assert set(FIELDS) == {f.name for f in dataclasses.fields(Params)} - {"model"}
    for name, (unit, _what, _allowed) in FIELDS.items():
        assert f"[{unit}]" in " ".join(proc.stdout.split()), name
    for option in ("--model", "--backend", "--points"):
        assert option in proc.stdout


def test_bounds_are_the_schemas():
    """The values the command line allows are those the configuration allows."""
    schema = load_schema(ROOT / "workflow/schemas/config.schema.yaml")
    keys = {**schema["properties"]["params"]["properties"]}
    keys.update(schema["properties"]["boundary"]["properties"])
    for name, (_unit, _what, allowed) in FIELDS.items():
        spec = keys[name]
        bound = (
            "> 0"
            if spec.get("exclusiveMinimum") == 0
            else ">= 0"
            if spec.get("minimum") == 0
            else "!= 0"
            if name == "q3_final_over_pi"  # settings.validate's semantic check
            else "any"
        )
        assert allowed == bound, name


def test_version():
    proc = cli("--version")
    assert proc.returncode == 0
    assert proc.stdout.strip() == f"brachistochrone {__version__}"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["solve", "-5"], "E0 = -5.0 J is not allowed; allowed: a number > 0"),
        (["solve", "ninety"], "argument E0: 'ninety' is not a number"),
        (["solve", "90", "--M", "-1"], "--M = -1.0 [kg] is not allowed; allowed: a number > 0"),
        (["solve", "90", "--k", "nan"], "argument --k: 'nan' is not a finite number"),
        (["solve", "90", "--q3_final_over_pi", "0"], "--q3_final_over_pi = 0.0 [-] is not"),
        (
            ["solve", "90", "--model", "other"],
            "--model other is not allowed without --system; allowed: one of as_printed, consistent",
        ),
        (["solve", "90", "--points", "1"], "--points = 1 is not allowed"),
        (["solve", "90", "--mass", "3"], "unrecognized arguments: --mass 3"),
        ([], "the following arguments are required: command"),
    ],
)
def test_bad_input_is_one_line(args, message):
    proc = cli(*args)
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and message in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr


def test_failed_solve_exits_non_zero_with_its_json():
    """Points that run out of mass (m0/k = 0.5 s) before the extremal arrives at 10 J: the
    physical reason is the one line, found where the continuation stops."""
    proc = cli("solve", "10", "--m0", "0.2", "--points", "3")
    assert proc.returncode == 1
    out = json.loads(proc.stdout)
    assert out["success"] is False and out["tf"] is None and out["status"] == 4
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("python -m brachistochrone: error: no motion at E0 = 10 J: ")
    assert "its t_f grows to m0/k = 0.5 s, when the points' mass m0 - k t runs out" in lines[0]
    assert lines[0].endswith(out["message"])


def test_no_motion_is_refused_with_the_bound_it_breaks():
    """The issue's example (m0 = 0.1 kg, k = 5 kg/s): refused before any model is derived,
    naming the parameters and the bound."""
    proc = cli("solve", "10", "--m0", "0.1", "--k", "5")
    assert proc.returncode == 1
    assert json.loads(proc.stdout)["status"] == 4
    assert proc.stderr.splitlines() == [
        "python -m brachistochrone: error: E0 = 10.0 is not allowed; allowed: a number >= "
        "1.86e+04 with params.m0 = 0.1 and params.k = 5 (no motion: the points' mass m0 - k t "
        "runs out at t = m0/k = 0.02 s, before the fastest possible arrival (>= 0.356 s at "
        "E0 = 10 J))"
    ]


@pytest.mark.slow
def test_native_without_a_compiler_is_one_line(compiled, tmp_path):
    seed_derivations(tmp_path)
    proc = cli(
        "solve",
        "90",
        "--backend",
        "native",
        CC="/nonexistent/cc",
        BRACHISTOCHRONE_CACHE=str(tmp_path),
    )
    assert proc.returncode == 1
    assert proc.stderr.splitlines() == [
        "python -m brachistochrone: error: C compiler '/nonexistent/cc' not found (set $CC, or "
        "install one: apt-get install gcc); the shooting backend 'native' needs it"
    ]


@pytest.mark.slow
def test_auto_without_a_compiler_warns_once_and_solves(compiled, tmp_path):
    seed_derivations(tmp_path)
    proc = cli(
        "solve", "90", "--points", "3", CC="/nonexistent/cc", BRACHISTOCHRONE_CACHE=str(tmp_path)
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["backend"] == "scipy"
    (line,) = proc.stderr.splitlines()
    assert line.startswith("warning: no working C compiler ('/nonexistent/cc' not found)")
