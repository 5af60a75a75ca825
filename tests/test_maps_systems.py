"""Maps and curves over a described system's own parameters (issue 26): the configuration of
a run of ``config/systems/offset-centre.yaml`` may vary its parameters by their names (``m_B``,
which the paper's disk has not) and only those, of its own variants, each refused before any
job in one line naming the key, the value and what is allowed; its default maps are none (the
defaults are the paper's); a map and a curve of it are solved on its own equations and meet
its critical energy at the run's point; their figures label the axes with the description's
units.
"""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml
from snakemake.utils import update_config

from brachistochrone.core.map_grid import AXES, linear_axis
from brachistochrone.core.params import ParameterError, Params
from brachistochrone.core.system import parameter_names, system, variant_of, with_parameters
from brachistochrone.reporting.map_figures import param_label
from brachistochrone.settings.schema import load as load_schema
from brachistochrone.settings.system import checked_run
from brachistochrone.settings.validate import ConfigError

ROOT = Path(__file__).resolve().parents[1]
OFFSET = "config/systems/offset-centre.yaml"
#: A run of the offset-centre system, as the README gives it.
RUN = {"system": OFFSET, "run": "x", "energies": [30, 60, "critical"]}
#: The critical energy [J] of offset-centre at its own values (the CLI's `critical`, README).
OFFSET_E0C = 51.00481495958128
#: A map's E0c (the root of the augmented system) against the CLI's (Newton on min_t N over
#: the dense output): they agree to the dense output's error in N, as for the paper's disk
#: (tests/test_maps_workflow.py, MAP_VS_NEWTON_TOL).
MAP_VS_NEWTON_TOL = 1e-8


def checked(given: dict):
    """The run's system and its configuration (the defaults with ``given`` over them), or the
    lines refusing it."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    update_config(config, copy.deepcopy(given))
    schema = load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")
    try:
        return checked_run(config, given, schema, ROOT, str), config
    except ConfigError as error:
        return None, error.problems


def grid(axes: dict, models=("derived",)) -> dict:
    return {"maps": {"grids": {"g": {"quantity": "E0c", "models": list(models), "energies": [],
                                     "axes": axes}}}}  # fmt: skip


def test_a_systems_own_parameter_is_a_map_axis():
    axes = {"m_B": {"low": 0, "high": 10, "points": 5}, "k": {"low": 0, "high": 0.8, "points": 5}}
    run, config = checked({**RUN, **grid(axes)})
    assert run is not None, config
    assert list(config["maps"]["grids"]) == ["g"]  # the paper's default map is not added
    assert config["maps"]["curves"] == {}


@pytest.mark.parametrize(
    "given, line",
    [
        (
            {**RUN, **grid({"q2_final": {"low": 0, "high": 1, "points": 2}})},
            'maps.grids.g.axes: the name "q2_final" is not allowed; allowed: one of "M", "m0", '
            '"k", "m_B", "v_r", "R", "g", "a" (the parameters of system offset-centre)',
        ),
        (
            grid({"m_B": {"low": 0, "high": 1, "points": 2}}, ["as_printed"]),
            'maps.grids.g.axes: the name "m_B" is not allowed; allowed: one of "M", "m0", "k", '
            '"v_r", "R", "g", "a", "q1_final_over_a", "q2_final", "q3_final_over_pi"',
        ),
        (
            {**RUN, **grid({"m_B": {"low": -1, "high": 10, "points": 5}})},
            "maps.grids.g.axes.m_B.low = -1 (system offset-centre): parameters.m_B.value: -1.0 "
            "is not allowed; allowed: a number >= 0 (sign: nonnegative)",
        ),
        (
            {**RUN, **grid({"m_B": {"low": 0, "high": 1, "points": 2}}, ["consistent"])},
            'maps.grids.g.models[0] = "consistent" is not allowed; allowed: one of "derived" '
            "(the variants of system offset-centre)",
        ),
        (
            {
                **RUN,
                "maps": {
                    "curves": {
                        "c": {"models": ["derived"], "parameter": "tau", "start": 0, "stop": 1}
                    }
                },
            },  # fmt: skip
            'maps.curves.c.parameter = "tau" is not allowed; allowed: one of "M", "m0", "k", '
            '"m_B", "v_r", "R", "g", "a" (the parameters of system offset-centre)',
        ),
        (
            {
                **RUN,
                "maps": {
                    "curves": {
                        "c": {"models": ["derived"], "parameter": "M", "start": 0, "stop": 1}
                    }
                },
            },  # fmt: skip
            "maps.curves.c.start = 0 (system offset-centre): parameters.M.value: 0.0 is not "
            "allowed; allowed: a number > 0 (sign: positive)",
        ),
    ],
    ids=["paper-only name", "system-only name", "sign", "paper's model", "curve", "curve sign"],
)
def test_a_name_or_value_the_system_has_not_is_refused_in_one_line(given, line):
    run, problems = checked(given)
    assert run is None
    assert problems == [line]


def test_a_systems_default_maps_are_none_and_the_target_says_how_to_give_one():
    run, config = checked(RUN)
    assert (config["maps"]["grids"], config["maps"]["curves"]) == ({}, {})
    message = run.no_maps()
    assert "\n" not in message
    assert "system offset-centre has no maps configured" in message
    assert "(M, m0, k, m_B, v_r, R, g, a)" in message and "(derived)" in message
    paper, config = checked({})
    assert list(config["maps"]["grids"]) == ["critical_energy"]  # the paper's keep theirs
    assert paper.parameter_units()["k"] == "kg/s"


def test_a_point_of_a_map_is_the_system_at_its_values():
    offset = system(ROOT / OFFSET)
    assert parameter_names(offset) == ("M", "m0", "k", "m_B", "v_r", "R", "g", "a")
    assert parameter_names(Params()) == AXES
    moved = with_parameters(offset, {"m_B": 2.5})
    assert moved.description.values()["m_B"] == 2.5 and variant_of(moved) == "derived"
    assert offset.description.values()["m_B"] == 5.0  # the base is left as it was
    with pytest.raises(ParameterError, match=r"parameters\.m_B\.value: -1\.0 is not allowed"):
        with_parameters(offset, {"m_B": -1.0})
    with pytest.raises(ParameterError, match="'tau' is not a parameter"):
        with_parameters(offset, {"tau": 1.0})


@pytest.fixture(scope="module")
def compiled_offset():
    from brachistochrone.symbolic.compile import compile_system

    offset = system(ROOT / OFFSET)
    return offset, compile_system(offset)


def test_a_map_over_a_systems_parameters_meets_its_critical_energy(compiled_offset):
    from brachistochrone.solving import maps

    offset, compiled = compiled_offset
    axes = {"m_B": linear_axis(0.0, 10.0, 5), "k": (0.4,)}
    rows = maps.map_chunk(offset, compiled, axes, 100, 0, search_start=30.0)
    assert [r["m_B"] for r in rows] == [0.0, 2.5, 5.0, 7.5, 10.0]
    assert all(r["success"] and r["model"] == "derived" for r in rows)
    (here,) = [r for r in rows if r["m_B"] == 5.0]
    assert here["E0c"] == pytest.approx(OFFSET_E0C, rel=MAP_VS_NEWTON_TOL)
    E0c = [r["E0c"] for r in rows]
    assert E0c == sorted(E0c)  # a heavier B on the axis C-eta: more energy to lift it


def test_a_curve_along_a_systems_parameter_meets_its_critical_energy(compiled_offset):
    from brachistochrone.solving.critical.curve import critical_curve

    offset, compiled = compiled_offset
    curve = critical_curve(offset, compiled, "m_B", 5.0, 6.0, search_start=30.0)
    assert curve.success, curve.message
    assert curve.rows[0]["m_B"] == 5.0
    assert curve.rows[0]["E0c"] == pytest.approx(OFFSET_E0C, rel=MAP_VS_NEWTON_TOL)
    assert curve.rows[-1]["m_B"] == 6.0
    assert {r["model"] for r in curve.rows} == {"derived"}  # the variant, as the map's rows


def test_the_axes_are_labelled_with_the_descriptions_units():
    run, _config = checked(RUN)
    units = run.parameter_units()
    assert param_label("m_B", units) == "$m_B$ [kg]"
    assert param_label("g", units) == "$g$ [m/s$^2$]"
    assert param_label("k") == "$k$ [kg/s]"  # the paper's, by default
    assert param_label("m_B") == "m_B"  # not a parameter of the paper's


#: A system whose body's mass is M - m0: each of M and m0 may take its axis's ends with the
#: other at its value, and not both at once.
COUPLED = """\
name: coupled
description: a ring whose own mass is what M leaves after m0
parameters:
  M: {value: 20.0, unit: kg, description: mass of the ring and A together, sign: positive}
  m0: {value: 10.0, unit: kg, description: initial mass of A, sign: positive}
  R: {value: 0.5, unit: m, description: radius, sign: positive}
  g: {value: 9.80665, unit: m/s^2, description: gravitational acceleration, sign: positive}
body: {mass: M - m0, inertia: (M - m0)*R**2}
points:
  - {name: A, at: [-R, 0], mass: m0, v_rel: [0, 0]}
gravity: g
final: [0.7, 0, pi/2]
"""


def test_a_corner_of_a_grid_the_description_refuses_is_named(tmp_path):
    path = tmp_path / "coupled.yaml"
    path.write_text(COUPLED)
    axes = {"M": {"low": 12, "high": 20, "points": 3}, "m0": {"low": 5, "high": 15, "points": 3}}
    run, problems = checked({"system": str(path), "run": "x", **grid(axes)})
    assert run is None
    (line,) = problems
    assert (
        line.startswith("maps.grids.g.axes = ") and "(system coupled): at M = 12, m0 = 15: " in line
    )
    assert "body.mass" in line, line


def test_a_map_table_names_any_parameter_and_no_other_column(tmp_path):
    from brachistochrone.core import catalog
    from brachistochrone.core.layouts import ArtifactError

    columns = catalog.MAP_LAYOUT.columns(["m_B", "k"], 0)
    assert columns == ("model", "m_B", "k", "E0c", "success", "reason", "t_star")
    path = tmp_path / "map.csv"
    row = {"model": "derived", "m_B": 5.0, "k": 0.4, "E0c": OFFSET_E0C, "success": True,
           "reason": "", "t_star": 0.32}  # fmt: skip
    catalog.MAP_TABLE.layout.write_rows(path, [row], columns)
    (read,) = catalog.MAP_TABLE.read(path)
    assert read["m_B"] == 5.0 and read["E0c"] == OFFSET_E0C
    path.write_text(path.read_text().replace("m_B", "E0", 1))  # a column's name as an axis
    with pytest.raises(ArtifactError, match="a map varies one or two different parameters"):
        catalog.MAP_TABLE.read(path)


def test_the_schema_names_no_parameter_of_its_own():
    from brachistochrone.settings import schema as config_schema

    raw = yaml.safe_load((ROOT / config_schema.SCHEMA).read_text())
    for node in config_schema.parameter_name_nodes(raw):
        assert "enum" not in node  # the names are the description's, filled in as it is read
        node["enum"] = ["M"]
        with pytest.raises(config_schema.SchemaError, match="the schema's maps name"):
            config_schema.complete(raw)
        del node["enum"]
