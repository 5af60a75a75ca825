"""The target ``maps`` on a reduced map and curve, in a copy of the repository.

A 3 x 2 grid of k x R (R = 0.1 m, where the consistent model's disk detaches at every energy
for most k, and the paper's 0.5 m) in chunks of 4 points, and the curve of the critical energy
along k from 0.2 to 0.6 at the paper's R: the table holds every model and point with the
columns the issue names, the failures with their reasons; the paper's point has the critical
energy of ``results/critical_energy.json`` and of the CLI; the curve's ends are the grid's; a
damaged chunk is solved again alone and the map comes back byte for byte.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest
import yaml
from sandbox import copy_repo, env_for, planned_jobs, snakemake

from brachistochrone.core import catalog

pytestmark = pytest.mark.workflow

#: The reduced maps section, replacing the default's (in the copy's config/config.yaml).
MAPS = {
    "chunk_points": 4,
    "grids": {
        "critical_energy": {
            "quantity": "E0c",
            "models": ["as_printed", "consistent"],
            "energies": [],
            "axes": {
                "k": {"low": 0.2, "high": 0.6, "points": 3},
                "R": {"low": 0.1, "high": 0.5, "points": 2},
            },
        }
    },
    "curves": {
        "along_k": {
            "models": ["as_printed", "consistent"],
            "parameter": "k",
            "start": 0.2,
            "stop": 0.6,
        }
    },
}
MODELS = ("as_printed", "consistent")
TREES = {"as_printed": "results", "consistent": "results/variants/consistent"}
#: The map's E0c (the root of the augmented system: N at t* from an integration to t*)
#: against the rule critical_energy's (Newton on min_t N over the dense output): the two
#: agree to the dense output's error in N, 2.8e-9 J at the consistent model's paper point.
MAP_VS_NEWTON_TOL = 1e-8
#: The CLI and the rule run the same search from the same start: the same number.
CLI_TOL = 1e-9
#: The curve's ends against the grid: both are roots of the same augmented system.
CURVE_VS_GRID_TOL = 1e-9


@pytest.fixture(scope="module")
def maps_run(tmp_path_factory):
    repo = copy_repo(tmp_path_factory.mktemp("maps"))
    config = repo / "config" / "config.yaml"
    text = yaml.safe_load(config.read_text())
    text["maps"] = MAPS
    config.write_text(yaml.safe_dump(text, sort_keys=False))
    targets = ["maps", *(f"{tree}/critical_energy.json" for tree in TREES.values())]
    proc = snakemake(repo, *targets)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return repo


def test_the_map_has_every_model_and_point(maps_run):
    table = maps_run / "results" / "maps" / "critical_energy.csv"
    header = table.read_text().splitlines()[0]
    assert header == "model,k,R,E0c,success,reason,t_star"
    rows = catalog.MAP_TABLE.read(table)
    points = [(r["model"], r["k"], r["R"]) for r in rows]
    expected = [(m, k, R) for m in MODELS for R in (0.1, 0.5) for k in (0.2, 0.4, 0.6)]
    assert points == expected  # model by model, the last axis slowest
    for row in rows:
        assert row["success"] == math.isfinite(row["E0c"])
        assert bool(row["reason"]) == (not row["success"])
    failed = [r for r in rows if not r["success"]]
    assert failed and all(r["model"] == "consistent" and r["R"] == 0.1 for r in failed)
    assert all("detaches" in r["reason"] for r in failed)
    chunks = sorted((maps_run / "results" / "maps" / "critical_energy").rglob("chunk_*.csv"))
    assert len(chunks) == 4  # 6 points in chunks of at most 4: two per model


def test_the_paper_point_is_the_critical_energy_of_the_run_and_of_the_cli(maps_run):
    rows = catalog.MAP_TABLE.read(maps_run / "results" / "maps" / "critical_energy.csv")
    for model, tree in TREES.items():
        record = catalog.CRITICAL_ENERGY.read(maps_run / tree / "critical_energy.json")
        (cell,) = [r for r in rows if r["model"] == model and (r["k"], r["R"]) == (0.4, 0.5)]
        assert abs(cell["E0c"] - record["E0c"]) <= MAP_VS_NEWTON_TOL
        cli = subprocess.run(
            [sys.executable, "-m", "brachistochrone", "critical", "--model", model],
            capture_output=True, text=True, env=env_for(maps_run), check=True,
        )  # fmt: skip
        found = json.loads(cli.stdout)
        assert found["success"] and abs(found["E0c"] - record["E0c"]) <= CLI_TOL


def test_the_curve_ends_on_the_grid(maps_run):
    curve = catalog.MAP_CURVE.read(maps_run / "results" / "maps" / "curves" / "along_k.csv")
    grid = catalog.MAP_TABLE.read(maps_run / "results" / "maps" / "critical_energy.csv")
    for model in MODELS:
        mine = [r for r in curve if r["model"] == model]
        *points, end = mine
        assert end["event"] == "stop" and end["detail"] == "reached k = 0.6"
        for row in (points[0], points[-1]):
            (cell,) = [
                g for g in grid if g["model"] == model and (g["k"], g["R"]) == (row["k"], 0.5)
            ]
            assert abs(cell["E0c"] - row["E0c"]) <= CURVE_VS_GRID_TOL
    for name in ("maps/critical_energy", "maps/curves/along_k"):
        assert (maps_run / "paper_figures" / f"{name}.png").stat().st_size > 0


def test_a_damaged_chunk_is_solved_again_alone(maps_run):
    table = maps_run / "results" / "maps" / "critical_energy.csv"
    before = table.read_bytes()
    chunk = maps_run / "results" / "maps" / "critical_energy" / "consistent" / "chunk_0.csv"
    chunk.write_text(chunk.read_text()[:-40])  # truncated mid-row
    dry = snakemake(maps_run, "maps", "-n")
    assert dry.returncode == 0, dry.stderr[-3000:]
    jobs = planned_jobs(dry.stdout)
    assert sorted(jobs) == ["map_chunk", "map_figure", "map_table", "maps"], jobs
    assert "chunk=0" in dry.stdout and "chunk=1" not in dry.stdout
    assert dry.stdout.count("rule map_chunk:") == 1
    proc = snakemake(maps_run, "maps")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "changed since it was made" in proc.stdout + proc.stderr
    assert table.read_bytes() == before


# -- a system of the user's: its own parameters, its own variant -------------------------------

#: A run of offset-centre (the README's energies) and a map over two of its parameters, one
#: the paper's disk has not (m_B), with a curve along it.
SYSTEM_RUN = ["system=config/systems/offset-centre.yaml", "run=offset", "energies=[30,60,critical]"]
SYSTEM_MAPS = {
    "chunk_points": 4,
    "grids": {
        "mB_k": {
            "quantity": "E0c",
            "models": ["derived"],
            "energies": [],
            "axes": {
                "m_B": {"low": 0.0, "high": 10.0, "points": 3},
                "k": {"low": 0.2, "high": 0.4, "points": 2},
            },
        }
    },
    "curves": {"along_mB": {"models": ["derived"], "parameter": "m_B", "start": 0.0, "stop": 5.0}},
}


@pytest.fixture(scope="module")
def system_maps_run(tmp_path_factory):
    repo = copy_repo(tmp_path_factory.mktemp("system-maps"))
    (repo / "maps.yaml").write_text(yaml.safe_dump({"maps": SYSTEM_MAPS}, sort_keys=False))
    targets = ["maps", "results/runs/offset/critical_energy.json"]
    proc = snakemake(repo, *targets, "--configfile", "maps.yaml", "--config", *SYSTEM_RUN)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return repo


def test_a_systems_map_is_over_its_own_parameters(system_maps_run):
    results = system_maps_run / "results" / "runs" / "offset"
    table = results / "maps" / "mB_k.csv"
    assert table.read_text().splitlines()[0] == "model,m_B,k,E0c,success,reason,t_star"
    rows = catalog.MAP_TABLE.read(table)
    assert [(r["m_B"], r["k"]) for r in rows] == [
        (m_B, k) for k in (0.2, 0.4) for m_B in (0.0, 5.0, 10.0)
    ]
    assert all(r["success"] and r["model"] == "derived" for r in rows)
    record = catalog.CRITICAL_ENERGY.read(results / "critical_energy.json")
    (cell,) = [r for r in rows if (r["m_B"], r["k"]) == (5.0, 0.4)]  # the run's point
    assert abs(cell["E0c"] - record["E0c"]) <= MAP_VS_NEWTON_TOL
    curve = catalog.MAP_CURVE.read(results / "maps" / "curves" / "along_mB.csv")
    *points, end = curve
    assert {r["model"] for r in curve} == {"derived"} and end["detail"] == "reached m_B = 5"
    (first,) = [r for r in rows if (r["m_B"], r["k"]) == (0.0, 0.4)]
    assert abs(points[0]["E0c"] - first["E0c"]) <= CURVE_VS_GRID_TOL
    assert abs(points[-1]["E0c"] - cell["E0c"]) <= CURVE_VS_GRID_TOL
    figures = system_maps_run / "paper_figures" / "runs" / "offset" / "maps"
    for name in ("mB_k", "curves/along_mB"):
        assert (figures / f"{name}.png").stat().st_size > 0
    assert not (system_maps_run / "results" / "maps").exists()  # the paper's stay untouched


def test_a_systems_run_without_maps_says_how_to_give_one(tmp_path):
    repo = copy_repo(tmp_path)
    proc = snakemake(repo, "maps", "--config", *SYSTEM_RUN)
    assert proc.returncode != 0
    (line,) = [s for s in proc.stderr.splitlines() if s.startswith("target maps:")]
    assert "system offset-centre has no maps configured" in line
    assert "Traceback" not in proc.stderr
    assert not (repo / "results").exists()
