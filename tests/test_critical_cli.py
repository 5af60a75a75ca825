"""``python -m brachistochrone critical`` (issue 20), run as a user runs it: the critical energy
of any parameter set as JSON; at the paper's parameters that of the pipeline's
locate_critical_energy, elsewhere the root that an independent bracketing of min_t F_N finds;
where there is none, exit status 1 with the reason in one line."""

from __future__ import annotations

import dataclasses
import json

import pytest
from sandbox import cli
from scipy.optimize import brentq

from brachistochrone import Params
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import MODELS
from brachistochrone.postprocess.extrema import min_normal_reaction
from brachistochrone.solving.continuation import cold_start, continue_to
from brachistochrone.solving.critical.energy import CRITICAL_ENERGY_XTOL, locate_critical_energy
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_model

KEYS = {"E0c", "t_star", "F_N_min", "tf", "p_final", "bracket", "evaluations", "success"}
KEYS |= {"message", "params", "backend"}

#: The bracketing's root against the command's: both to CRITICAL_ENERGY_XTOL of the root of
#: min_t F_N, the one on the fine grid of F_N itself, the other by Newton on min_t F_N |v_b|
#: (measured: <= 2e-11 J).
BRACKET_AGREEMENT = 2 * CRITICAL_ENERGY_XTOL

#: Parameter sets away from the paper's: a larger disk at a higher mass rate (E0c ~ 305 J),
#: and the consistent model on a small disk, whose E0c (~43 J) is below the search start of
#: 100 J: the search first steps down to energies where the disk rolls.
ELSEWHERE = [
    ("as_printed", {"k": 0.8, "R": 0.75}),
    ("consistent", {"k": 0.4, "R": 0.25}),
]


def run(*args):
    proc = cli("critical", *args)
    out = json.loads(proc.stdout) if proc.stdout else None
    return proc, out


@pytest.mark.parametrize("model", MODELS)
def test_the_paper_critical_energy(model):
    proc, out = run("--model", model)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    assert set(out) == KEYS and out["success"] is True and out["message"] == "converged"
    assert out["params"] == dataclasses.asdict(Params(model=model))
    search = DEFAULTS["critical"]
    located = locate_critical_energy(
        Params(model=model), compile_model(model), search["search_start"], search["growth"]
    )
    assert abs(out["E0c"] - located.E0c) <= CRITICAL_ENERGY_XTOL
    assert abs(out["t_star"] - located.t_star) <= 1e-12
    assert out["tf"] == located.solution.tf and out["evaluations"] == located.evaluations
    low, high = out["bracket"]
    assert low < out["E0c"] < high


@pytest.mark.parametrize(("model", "changes"), ELSEWHERE)
def test_an_independent_bracketing_finds_the_same_root(model, changes):
    """scipy's brentq on min_t F_N (the fine-grid search of every case) over E0, each value
    from a solve converged to round-off, between 0.9 E0c (rolls) and E0c + 0.01 J (detaches;
    the needle of F_N turns it to ~-770 N a little further up)."""
    options = [f"--{k}={v}" for k, v in changes.items()]
    proc, out = run("--model", model, *options)
    assert proc.returncode == 0, proc.stderr
    params, compiled = Params(model=model, **changes), compile_model(model)
    shooter = ShootingMap(params, compiled)
    start = cold_start(shooter, out["E0c"])

    def g(E0):
        result = shooter.newton(continue_to(shooter, start, E0).z, E0, min_iter=1)
        assert result.success, result.message
        return min_normal_reaction(shooter.trajectory(result, 2), compiled, params)[1]

    low, high = 0.9 * out["E0c"], out["E0c"] + 0.01
    assert g(low) > 0 > g(high)
    root = brentq(g, low, high, xtol=CRITICAL_ENERGY_XTOL / 2, rtol=1e-15)
    assert abs(root - out["E0c"]) <= BRACKET_AGREEMENT


def test_no_critical_energy_exits_1_with_the_reason():
    """The consistent model's small disk at k = 0.3 kg/s detaches at every energy."""
    proc, out = run("--model", "consistent", "--R", "0.1", "--k", "0.3")
    assert proc.returncode == 1
    assert out["success"] is False and out["E0c"] is None and out["p_final"] == [None] * 3
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    prefix = "python -m brachistochrone: error: critical energy: the disk detaches at every energy"
    assert lines[0].startswith(prefix) and out["message"] in lines[0]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--growth", "1"], "--growth = 1.0 is not allowed; allowed: a number > 1"),
        (["--search_start", "0"], "--search_start = 0.0 [J] is not allowed; allowed: a number > 0"),
        (["--R", "-1"], "--R = -1.0 [m] is not allowed; allowed: a number > 0"),
        (["--k", "inf"], "argument --k: 'inf' is not a finite number"),
        (["90"], "unrecognized arguments: 90"),
    ],
)
def test_bad_input_is_one_line(args, message):
    proc = cli("critical", *args)
    assert proc.returncode == 2 and proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and message in lines[0], proc.stderr


def test_help_names_every_parameter():
    proc = cli("critical", "--help")
    assert proc.returncode == 0
    for field in dataclasses.fields(Params):
        assert f"--{field.name}" in proc.stdout, field.name
    for option in ("--backend", "--search_start", "--growth"):
        assert option in proc.stdout
