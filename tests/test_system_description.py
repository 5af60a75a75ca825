"""System descriptions (issue 25): the YAML format, its formulas and every refusal.

A refusal is one line that names the file, the key (or the symbol) and what is allowed; a
formula is parsed into plain data and never run, so ``__import__('os')`` in a mass law is
refused before anything else sees it.
"""

from __future__ import annotations

import copy
import math

import pytest
import yaml
from sandbox import ROOT

from brachistochrone.core.description import (
    DescriptionError,
    load,
    loads,
    with_values,
)
from brachistochrone.core.expressions import evaluate, parse
from brachistochrone.core.params import PARAM_NAMES, Params

SYSTEMS = ROOT / "config" / "systems"

#: The example of issue 25, key for key: a file with exactly these keys is valid.
EXAMPLE = """\
name: uniform-exponential            # used in messages and reports
description: a uniform disk whose points lose mass exponentially
parameters:                          # every symbol the expressions use besides t
  M:   {value: 20.0, unit: kg, description: body mass}
  m0:  {value: 10.0, unit: kg, description: initial mass of each point}
  tau: {value: 25.0, unit: s, description: time constant of the mass laws}
  v_r: {value: 10.0, unit: m/s, description: relative speed of the expelled particles}
  R:   {value: 0.5, unit: m, description: radius}
  g:   {value: 9.80665, unit: m/s^2, description: gravitational acceleration}
  a:   {value: 1.0, unit: m, description: length scale of the final position}
body: {mass: M, inertia: M*R**2/2}   # inertia about C, the body's own centre and frame origin
points:                              # body frame: xi along lambda (the axis C-xi), eta along mu
  - {name: A, at: [-R, 0], mass: m0*exp(-t/tau), v_rel: [-v_r, 0]}
  - {name: B, at: [R, 0],  mass: m0*exp(-t/tau), v_rel: [0, -v_r]}
gravity: g                           # uniform, along -y, on the body and on every point
forces: [0, 0, 0]                    # optional: non-potential generalized forces Q^w (eq. 6)
final: [0.7*a, 0, pi/2]              # q(t_f), eq. (13); q(0) = 0 and E(0) = E0, eq. (12)
"""

BASE = yaml.safe_load(EXAMPLE)


def variant(change) -> str:
    """The example with ``change(data)`` applied, as YAML text."""
    data = copy.deepcopy(BASE)
    change(data)
    return yaml.safe_dump(data, sort_keys=False)


def refusal(text: str) -> str:
    with pytest.raises(DescriptionError) as info:
        loads(text, source="systems/test.yaml")
    message = str(info.value)
    assert "\n" not in message, message
    assert message.startswith("test.yaml: "), message
    return message


# -- valid files -----------------------------------------------------------------------------


def test_the_example_with_exactly_its_keys_is_valid():
    desc = loads(EXAMPLE, source="example.yaml")
    assert desc.name == "uniform-exponential"
    assert list(desc.parameters) == ["M", "m0", "tau", "v_r", "R", "g", "a"]
    assert desc.parameters["tau"].value == 25.0 and desc.parameters["tau"].unit == "s"
    assert [p.name for p in desc.points] == ["A", "B"]
    assert desc.final_values() == (0.7, 0.0, math.pi / 2)
    assert desc.equation_parameters() == ("M", "m0", "tau", "v_r", "R", "g")
    assert desc.final_parameters() == ("a",)
    assert desc.model_variants == ("derived",)


def test_the_uniform_exponential_file_is_the_example():
    assert yaml.safe_load((SYSTEMS / "uniform-exponential.yaml").read_text()) == BASE


def test_forces_are_optional():
    desc = loads(variant(lambda d: d.pop("forces")))
    assert [e.tree for e in desc.forces] == [("num", 0)] * 3


@pytest.mark.parametrize("path", sorted(SYSTEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_system_file_loads(path):
    desc = load(path)
    assert desc.name == path.stem
    assert desc.description.strip()
    assert len(desc.sha256) == 64
    assert all(p.description and p.unit for p in desc.parameters.values())


def test_the_paper_file_has_the_papers_parameters_and_final_position():
    desc = load(SYSTEMS / "paper.yaml")
    paper = Params()
    assert desc.equation_parameters() == PARAM_NAMES
    assert desc.final_parameters() == ("a", "q1_final_over_a", "q2_final", "q3_final_over_pi")
    assert tuple(desc.values()[n] for n in PARAM_NAMES) == paper.physical
    assert desc.final_values() == paper.q_final
    assert desc.derived == "consistent"  # its key derived names the derived equations
    assert desc.model_variants == ("as_printed", "consistent")  # in the order of their names


def test_only_the_paper_declares_a_second_variant():
    for path in SYSTEMS.glob("*.yaml"):
        desc = load(path)
        assert desc.variants == (("as_printed",) if path.stem == "paper" else ())


def test_with_values_sets_and_rechecks():
    desc = load(SYSTEMS / "paper.yaml")
    changed = with_values(desc, {"k": 0.2, "q3_final_over_pi": 1.0})
    assert changed.parameters["k"].value == 0.2
    assert changed.final_values()[2] == math.pi
    assert changed.overrides == {"k": 0.2, "q3_final_over_pi": 1.0}
    assert desc.parameters["k"].value == 0.4  # the original is unchanged
    with pytest.raises(DescriptionError, match=r"parameters\.M\.value: -1"):
        with_values(desc, {"M": -1})
    with pytest.raises(DescriptionError, match="'b' is not a parameter; allowed: M, m0"):
        with_values(desc, {"b": 1.0})
    with pytest.raises(DescriptionError, match="final\\[2\\]"):
        with_values(desc, {"q3_final_over_pi": 0.0})
    with pytest.raises(DescriptionError, match=r"parameters\.k\.value: \.nan"):
        with_values(desc, {"k": math.nan})


def test_with_values_rechecks_the_inertia():
    desc = loads(
        variant(
            lambda d: (
                d["parameters"].update(I={"value": 1.0, "unit": "kg m^2", "description": "inertia"})
                or d["body"].update(inertia="I")
            )
        )
    )
    with pytest.raises(DescriptionError, match=r"body\.inertia: 'I' = -2\.0 .*a value > 0"):
        with_values(desc, {"I": -2.0})


def test_a_string_value_of_a_decimal_number_counts_as_the_number():
    """PyYAML reads 1e-3 (no dot) as a string; a parameter's value takes it as the number."""
    desc = loads(EXAMPLE.replace("value: 25.0", "value: 2.5e1"))
    assert desc.parameters["tau"].value == 25.0


# -- refusals --------------------------------------------------------------------------------


def test_a_missing_key():
    message = refusal(variant(lambda d: d.pop("gravity")))
    assert "the key gravity is missing; required: name, description, parameters" in message


def test_an_unknown_key_names_the_allowed_keys():
    message = refusal(variant(lambda d: d.update(friction=0.1)))
    assert "the key 'friction' is not known; allowed keys: name, description, parameters, " in (
        message
    )
    assert "forces, variants, derived" in message


def test_an_unknown_key_of_a_point():
    message = refusal(variant(lambda d: d["points"][0].update(colour="red")))
    assert "points[0]: the key 'colour' is not known; allowed keys: name, at, mass, v_rel" in (
        message
    )


@pytest.mark.parametrize(
    ("change", "key"),
    [
        (lambda d: d["points"][0].update(at=["-R", 0, 0]), "points[0].at"),
        (lambda d: d["points"][1].update(v_rel=["-v_r"]), "points[1].v_rel"),
        (lambda d: d.update(final=[0.7, 0]), "final"),
        (lambda d: d.update(forces=[0, 0]), "forces"),
    ],
)
def test_a_wrong_vector_length(change, key):
    message = refusal(variant(change))
    assert f"{key}: [" in message and "allowed: a list of " in message


def test_an_unknown_symbol_is_named():
    message = refusal(variant(lambda d: d["points"][0].update(mass="m1*exp(-t/tau)")))
    assert "points[0].mass: 'm1*exp(-t/tau)' uses the unknown symbol 'm1'" in message
    assert "the parameters (M, m0, tau, v_r, R, g, a)" in message


def test_a_mass_law_that_depends_on_q():
    message = refusal(variant(lambda d: d["points"][1].update(mass="m0 - q1")))
    assert "points[1].mass: 'm0 - q1' uses q1, which this key may not depend on" in message
    assert "a mass law m(t) depends on t only, eq. 1" in message


def test_constants_may_not_depend_on_time():
    message = refusal(variant(lambda d: d["body"].update(inertia="M*R**2*t")))
    assert "body.inertia: 'M*R**2*t' uses t, which this key may not depend on" in message
    message = refusal(variant(lambda d: d["points"][0].update(at=["-R*t", 0])))
    assert "points[0].at[0]" in message


def test_forces_may_not_use_velocities():
    message = refusal(variant(lambda d: d.update(forces=["-p1", 0, 0])))
    assert "forces[0]: '-p1' uses the unknown symbol 'p1' (Q^w of eq. 6, in q and t only)" in (
        message
    )
    loads(variant(lambda d: d.update(forces=["-q1*sin(t)", "q2", "-q3"])))  # q and t are fine


def test_an_inertia_not_positive_at_the_values():
    message = refusal(variant(lambda d: d["body"].update(inertia="-M*R**2/2")))
    assert "body.inertia: '-M*R**2/2' = -2.5 at the given values (M = 20.0" in message
    assert "allowed: a value > 0" in message
    message = refusal(variant(lambda d: d["body"].update(inertia=0)))
    assert "body.inertia" in message


def test_a_point_without_a_mass_law():
    message = refusal(variant(lambda d: d["points"][0].pop("mass")))
    assert "points[0]: the key mass is missing; required: name, at, mass, v_rel" in message
    message = refusal(variant(lambda d: d["points"][0].update(mass=None)))
    assert "points[0].mass: null is not allowed; allowed: a mass law m(t)" in message


def test_a_final_position_equal_to_the_start():
    message = refusal(variant(lambda d: d.update(final=[0, "0*a", "0*pi"])))
    assert "final: [0, 0*a, 0*pi] = [0, 0, 0] is the start q(0) = 0 (eq. 12)" in message


def test_a_final_angle_of_zero():
    message = refusal(variant(lambda d: d.update(final=["0.7*a", 0, 0])))
    assert "final[2]: '0' = 0 at the given values" in message
    assert "a final angle other than 0 (the control moment u3 of eq. 15 divides by dq3/dt" in (
        message
    )


@pytest.mark.parametrize("value", [math.inf, -math.inf, math.nan, "abc", True, None, [1.0]])
def test_a_parameter_value_that_is_not_a_finite_number(value):
    message = refusal(variant(lambda d: d["parameters"]["tau"].update(value=value)))
    assert "parameters.tau.value: " in message and "allowed: a finite number" in message


def test_a_sign_bounds_the_value():
    message = refusal(variant(lambda d: d["parameters"]["M"].update(value=-1.0, sign="positive")))
    assert "parameters.M.value: -1.0 is not allowed; allowed: a number > 0 (sign: positive)" in (
        message
    )
    message = refusal(variant(lambda d: d["parameters"]["M"].update(sign="big")))
    assert "parameters.M.sign: 'big' is not allowed; allowed: one of positive" in message


def test_a_duplicate_point_name():
    message = refusal(variant(lambda d: d["points"][1].update(name="A")))
    assert "points[1].name: 'A' is the name of points[0] too" in message


@pytest.mark.parametrize("name", ["C", "b", "r0", "rf", "my point", "x,y", "1A", "_A"])
def test_a_point_name_that_would_clash_in_the_tables(name):
    """A point's path is the columns x_<name>, y_<name> beside C's and the centrodes'."""
    message = refusal(variant(lambda d: d["points"][1].update(name=name)))
    assert f"points[1].name: {name!r} is not allowed; allowed: a word of letters" in message


def test_a_key_written_twice():
    message = refusal(
        EXAMPLE.replace("  R:   {value: 0.5", "  M: {value: 1.0}\n  R:   {value: 0.5")
    )
    assert "the key 'M' is written twice" in message


@pytest.mark.parametrize("name", ["t", "pi", "sin", "exp", "q1", "p3", "u1", "lambda3", "_x"])
def test_reserved_parameter_names(name):
    message = refusal(
        variant(
            lambda d: d["parameters"].update({name: {"value": 1.0, "unit": "", "description": ""}})
        )
    )
    assert f"parameters: the name '{name}' " in message


def test_the_variant_as_printed_needs_the_papers_parameters():
    message = refusal(variant(lambda d: d.update(variants=["as_printed"])))
    assert "variants: [as_printed] is not allowed for equation parameters (M, m0, tau" in message
    message = refusal(variant(lambda d: d.update(variants=["other"])))
    assert "allowed: a list of as_printed" in message


def test_the_key_derived_names_the_derived_equations():
    """A system's models are its derived equations' name and its declared variants, read from
    the file in the order of their names; the paper names its derived equations consistent."""
    desc = loads(variant(lambda d: d.update(derived="smooth")))
    assert desc.derived == "smooth" and desc.model_variants == ("smooth",)
    assert desc.is_derived("smooth") and not desc.is_derived("derived")
    paper = load(SYSTEMS / "paper.yaml")
    assert (paper.derived, paper.variants) == ("consistent", ("as_printed",))


@pytest.mark.parametrize("name", ["as_printed", "two words", "1st", "", 3, None])
def test_a_derived_name_that_is_not_a_word_or_is_a_variant(name):
    message = refusal(variant(lambda d: d.update(derived=name)))
    assert "derived: " in message and "is not allowed; allowed: a word of letters" in message
    assert "other than as_printed" in message


def test_not_yaml():
    assert "the file is not YAML" in refusal("name: [unclosed\n")
    assert "is not a mapping" in refusal("- a list\n")


# -- formulas: parsed, never run -------------------------------------------------------------


@pytest.mark.parametrize(
    ("formula", "reason"),
    [
        ("__import__('os')", "calls '__import__' (names may not start with _)"),
        ("os.system(1)", "uses attribute access"),
        ("m0.real", "uses attribute access"),
        ("(lambda: m0)()", "calls"),
        ("lambda t: m0", "uses a lambda"),
        ("'m0'", "uses a string"),
        ("_x", "uses the name '_x' (names may not start with _)"),
        ("m0[0]", "uses a subscript"),
        ("eval('m0')", "calls 'eval', which is not one of the functions"),
        ("exp(x=t)", "calls exp with a keyword argument"),
        ("m0 if t else 1", "uses a conditional expression"),
        ("m0 > t", "uses a comparison"),
        ("m0 % 2", "uses the operator %"),
        ("sin", "uses the function sin without calling it"),
        ("exp(t, 2)", "calls exp with 2 arguments"),
        ("m0 - ", "is not a formula Python's parser reads"),
        ("True", "uses True"),
        ("1j", "uses 1j"),
        ("[m0]", "uses a list"),
        ("f'{m0}'", "uses a string"),
    ],
)
def test_a_mass_law_that_is_not_a_formula(formula, reason):
    message = refusal(variant(lambda d: d["points"][0].update(mass=formula)))
    assert f"points[0].mass: {formula!r} {reason}" in message
    assert "allowed: numbers, + - * / **, parentheses, pi, t, the parameters (M, m0," in message
    assert "the functions sin, cos, tan" in message


def test_import_in_a_mass_law_is_refused_and_not_run(tmp_path):
    marker = tmp_path / "ran"
    formula = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    message = refusal(variant(lambda d: d["points"][0].update(mass=formula)))
    assert "points[0].mass: " in message and "uses attribute access" in message
    message = refusal(variant(lambda d: d["points"][0].update(mass="__import__('os')")))
    assert "points[0].mass: \"__import__('os')\" calls '__import__'" in message
    assert not marker.exists()


def test_trees_are_plain_data():
    e = parse("-m0*exp(-t/tau) + 2**0.5 - pi", key="k", parameters=("m0", "tau"), variables=("t",))
    assert e.tree == (
        "sub",
        (
            "add",
            (
                "mul",
                ("neg", ("sym", "m0")),
                ("call", "exp", ("div", ("neg", ("sym", "t")), ("sym", "tau"))),
            ),
            ("pow", ("num", 2), ("num", 0.5)),
        ),
        ("pi",),
    )
    assert e.names == {"m0", "tau", "t"}
    assert parse(2.5, key="k", parameters=()).tree == ("num", 2.5)


def test_the_evaluator():
    tree = parse(
        "m0*exp(-t/tau) + sqrt(4)", key="k", parameters=("m0", "tau"), variables=("t",)
    ).tree
    assert evaluate(tree, {"m0": 10.0, "tau": 25.0, "t": 25.0}) == 10.0 * math.exp(-1) + 2.0
    for formula in ("1/0", "log(0 - 1)", "10.0**400", "(0 - 8)**(1/3)", "sqrt(0 - 1)"):
        assert math.isnan(evaluate(parse(formula, key="k", parameters=()).tree, {})), formula


def test_a_formula_without_a_finite_value_at_the_start():
    message = refusal(variant(lambda d: d["points"][0].update(mass="m0*log(t)")))
    assert "points[0].mass: 'm0*log(t)' has no finite value at t = 0, q = 0" in message


# -- the format's README ---------------------------------------------------------------------


def readme_block(language: str) -> str:
    text = (SYSTEMS / "README.md").read_text()
    return text.split(f"```{language}\n", 1)[1].split("```", 1)[0]


def test_the_readme_example_is_the_example():
    assert yaml.safe_load(readme_block("yaml")) == BASE


def test_the_readme_refusal_is_the_one_given():
    text = (SYSTEMS / "README.md").read_text()
    shown = next(line.strip() for line in text.splitlines() if "os.system(1)" in line)
    assert refusal(variant(lambda d: d["points"][0].update(mass="os.system(1)"))) == shown
