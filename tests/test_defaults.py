"""One source for each config fact: the defaults, the schema, the generated files, the env file.

``core/defaults.py`` holds every default; the schema holds types, bounds and words and no
default (the paper's parameters' words and bounds are those of ``config/systems/paper.yaml``,
``tests/test_meanings.py``); ``config/config.yaml`` and ``config/README.md`` are generated from
them (:mod:`brachistochrone.settings.docs`); ``core/params.py``'s rules are the schema's. Each
test here fails when one of them drifts from another.
"""

from __future__ import annotations

import inspect

import pytest
import yaml
from sandbox import ROOT

from brachistochrone.core import tolerances
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import ENERGY_RULE, MODEL_RULE, MODELS, RULES, Params
from brachistochrone.core.solver_setting import DEFAULT_SOLVER, SolverSetting
from brachistochrone.settings import docs
from brachistochrone.settings.validate import meaning

#: The schema as written, and as every reader sees it (the paper's parameters' words and bounds
#: added from config/systems/paper.yaml).
RAW_SCHEMA = yaml.safe_load((ROOT / docs.SCHEMA).read_text())
SCHEMA = docs.load_schema(ROOT)
CONFIG_TEXT = (ROOT / docs.CONFIG).read_text()
BOUNDS = ("exclusiveMinimum", "minimum", "exclusiveMaximum", "maximum")


def named(schema) -> bool:
    """Whether a schema is a mapping of names (the maps' grids, a map's axes): its keys are
    the user's, each value of the one schema ``additionalProperties``."""
    return isinstance(schema.get("additionalProperties"), dict)


def keys_of_config(value, prefix="", schema=SCHEMA) -> list[str]:
    """Dotted keys of a nested configuration (lists are values; so is a mapping of names)."""
    out = []
    for key, sub in value.items():
        out.append(prefix + key)
        inner = schema.get("properties", {}).get(key, {})
        if isinstance(sub, dict) and not named(inner):
            out += keys_of_config(sub, f"{prefix}{key}.", inner)
    return out


def keys_of_schema(schema, prefix="") -> list[str]:
    out = []
    for key, sub in schema.get("properties", {}).items():
        out.append(prefix + key)
        if sub.get("type") == "object" and not named(sub):
            out += keys_of_schema(sub, f"{prefix}{key}.")
    return out


def objects_of(schema, path="(top)"):
    """Every object schema with keys of its own, a mapping of names' values included."""
    if named(schema):
        yield from objects_of(schema["additionalProperties"], f"{path}.<name>")
        return
    yield path, schema
    for key, sub in schema.get("properties", {}).items():
        if sub.get("type") == "object":
            yield from objects_of(sub, f"{path}.{key}")


# -- the generated files -----------------------------------------------------------------------


def test_committed_files_are_what_the_generator_writes():
    assert docs.stale(ROOT) == [], (
        "run: PYTHONPATH=src python -m brachistochrone.settings.docs --write"
    )


def test_defaults_schema_and_config_have_the_same_keys():
    from_defaults = keys_of_config(DEFAULTS)
    assert from_defaults == keys_of_schema(SCHEMA)
    assert from_defaults == keys_of_config(yaml.safe_load(CONFIG_TEXT))


def test_config_reads_back_as_the_defaults_with_their_types():
    """The artifacts embed these values: 20.0 must stay a float, 2001 an int, 1e-12 a number."""
    assert docs.same_typed(yaml.safe_load(CONFIG_TEXT), DEFAULTS)


def test_config_comments_cite_the_schema():
    assert "  M: 20.0" in CONFIG_TEXT and "# Disk mass [kg], eq. (40)" in CONFIG_TEXT
    assert "rtol: 1.0e-12" in CONFIG_TEXT
    assert all(len(line) <= docs.WIDTH for line in CONFIG_TEXT.splitlines())


def test_readme_has_one_row_per_key():
    text = (ROOT / docs.README).read_text()
    for key in keys_of_schema(SCHEMA):
        sub = SCHEMA["properties"][key] if "." not in key else None
        if sub is not None and sub.get("type") == "object":
            assert f"### `{key}`" in text, key
        else:
            assert text.count(f"\n| `{key}` |") == 1, key


@pytest.mark.parametrize(
    ("value", "text"),
    [(1e-12, "1.0e-12"), (1e16, "1.0e+16"), (20.0, "20.0"), (2001, "2001"), (9.80665, "9.80665")],
)
def test_scalars_read_back_as_written(value, text):
    assert docs.scalar(value) == text
    assert docs.same_typed(yaml.safe_load(text), value)


@pytest.mark.parametrize("value", ["critical", "paper", "1e-12", "yes", "null", "a b", "10"])
def test_strings_read_back_as_strings(value):
    assert yaml.safe_load(docs.scalar(value)) == value


def test_generator_refuses_what_does_not_read_back():
    bad = {**DEFAULTS, "params": {**DEFAULTS["params"], "M": 20}}
    assert docs.same_typed(yaml.safe_load(docs.config_yaml(DEFAULTS, SCHEMA)), DEFAULTS)
    assert not docs.same_typed(bad, DEFAULTS)


# -- the schema ------------------------------------------------------------------------------


def test_schema_has_no_defaults():
    def defaults_in(node, path):
        if isinstance(node, dict):
            for key, sub in node.items():
                if key == "default":
                    yield path
                yield from defaults_in(sub, f"{path}.{key}")
        elif isinstance(node, list):
            for i, sub in enumerate(node):
                yield from defaults_in(sub, f"{path}[{i}]")

    assert list(defaults_in(RAW_SCHEMA, "schema")) == []


def test_schema_requires_every_key():
    for path, obj in objects_of(SCHEMA):
        assert obj.get("required") == list(obj["properties"]), path
        assert obj.get("additionalProperties") is False, path


def test_every_key_is_described():
    for key in keys_of_schema(SCHEMA):
        node = SCHEMA
        for part in key.split("."):
            node = node["properties"][part]
        assert meaning(node), key


def test_new_keys_are_spelled_as_agreed():
    assert DEFAULTS["run"] == "paper" and DEFAULTS["solver"]["backend"] == "auto"
    assert SCHEMA["properties"]["run"]["pattern"] == "^[A-Za-z0-9][A-Za-z0-9._-]*$"
    assert SCHEMA["properties"]["solver"]["properties"]["backend"]["enum"] == [
        "auto",
        "native",
        "scipy",
    ]


# -- the rules of Params are the schema's -----------------------------------------------------


@pytest.mark.parametrize("field", sorted(RULES))
def test_params_rules_are_the_schemas(field):
    rule = RULES[field]
    section, key = rule.key.split(".")
    sub = SCHEMA["properties"][section]["properties"][key]
    assert key == field
    assert sub["type"] == "number"
    assert {b: sub[b] for b in BOUNDS if b in sub} == rule.bounds
    assert meaning(sub) == rule.meaning


def test_model_rule_is_the_schemas():
    sub = SCHEMA["properties"]["model"]
    assert tuple(sub["enum"]) == MODELS
    assert meaning(sub) == MODEL_RULE.meaning


def test_energy_rule_is_within_the_schemas():
    """solve() takes any positive finite E0; the config's items add the cap 1e6 J."""
    number = SCHEMA["properties"]["energies"]["items"]["oneOf"][0]
    assert number["exclusiveMinimum"] == ENERGY_RULE.bounds["exclusiveMinimum"]


# -- the Python defaults read DEFAULTS -------------------------------------------------------


def test_params_and_grid_defaults_are_the_defaults():
    from brachistochrone.postprocess.case_analysis import GridSettings

    assert Params().as_dict() == {
        **DEFAULTS["params"],
        **DEFAULTS["boundary"],
        "model": DEFAULTS["model"],
    }
    assert GridSettings().__dict__ == DEFAULTS["analysis"]


def test_solver_keyword_defaults_are_the_defaults():
    from brachistochrone import api
    from brachistochrone.solving import extremal, shooting

    solver = DEFAULTS["solver"]
    for function in (api.solve, shooting.ShootingMap):
        parameters = inspect.signature(function).parameters
        assert parameters["rtol"].default == solver["rtol"], function
        assert parameters["atol"].default == solver["atol"], function
        assert parameters["backend"].default == solver["backend"], function
        if "n_points" in parameters:
            assert parameters["n_points"].default == solver["trajectory_points"], function
    assert DEFAULT_SOLVER == SolverSetting.from_config(solver)
    for function in (extremal.solve_tpbvp, extremal.tolerance_halving):
        assert inspect.signature(function).parameters["solver"].default == DEFAULT_SOLVER
    points = inspect.signature(extremal.solve_tpbvp).parameters["n_points"].default
    assert points == solver["trajectory_points"]


def test_tolerances_hold_no_config_default():
    assert not hasattr(tolerances, "RTOL") and not hasattr(tolerances, "ATOL")


# -- the environment file --------------------------------------------------------------------


def lock_pins() -> dict:
    """The pins of the runtime and of the `direct` extra (the rules' software)."""
    pins = {}
    for name in ("runtime.txt", "direct.txt"):
        for line in (ROOT / "requirements" / name).read_text().splitlines():
            if "==" in line and not line.lstrip().startswith("#"):
                package, version = line.split("==", 1)
                pins[package.strip().lower().replace("_", "-")] = version.strip()
    return pins


def env_pins() -> dict:
    env = yaml.safe_load((ROOT / "workflow/envs/replication.yaml").read_text())
    pins = {}
    for dependency in env["dependencies"]:
        name, _, version = dependency.partition("=")
        pins[name.strip().lower().replace("_", "-")] = version.strip()
    return pins


def test_every_env_pin_is_the_locks():
    lock = lock_pins()
    pins = env_pins()
    assert pins.pop("python") == "3.11"
    wrong = {name: (version, lock.get(name)) for name, version in pins.items()}
    assert {n: v for n, v in wrong.items() if v[0] != v[1]} == {}


def test_env_names_the_libraries_the_package_imports():
    """casadi (the direct method) is pinned; pandas, which nothing imports, is not."""
    pins = env_pins()
    assert "casadi" in pins
    sources = [p.read_text() for p in (ROOT / "src").rglob("*.py")]
    sources += [p.read_text() for p in (ROOT / "workflow").rglob("*.py")]
    assert not any("import pandas" in s or "from pandas" in s for s in sources)
    assert "pandas" not in pins
