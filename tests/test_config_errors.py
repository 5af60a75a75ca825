"""Bad configurations are rejected before any job, with a message naming key, value and rule.

Each bad configuration is tried through :func:`brachistochrone.settings.validate.check`
directly, and one of each kind also through ``snakemake -n`` in a copy of the repository (the
message the user sees on stderr, no traceback, nothing written), merged into as few config
files as the checks allow. Values given with ``--config`` are read as a
config file would give them (:func:`brachistochrone.settings.validate.read_command_line`).

A table of cases, one per kind of bad value, hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import copy
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml
from sandbox import ROOT, copy_repo, snakemake, write_config

from brachistochrone.core.cases import case_key
from brachistochrone.settings.schema import load as load_schema
from brachistochrone.settings.validate import ConfigError, check, read_command_line, report

SCHEMA = load_schema(ROOT / "workflow/schemas/config.schema.yaml")
DEFAULT = yaml.safe_load((ROOT / "config/config.yaml").read_text())

#: (override file given with --configfile, a line the message must contain).
BAD_OVERRIDES = [
    (
        "energy: [10]\n",
        "energy is not a known key; allowed top-level keys: run, system, model, params, boundary, "
        "energies, solver, critical, analysis, figures, study, sweep",
    ),
    ("params: {mass: 20}\n", "params.mass is not a known key; allowed keys of params: M, m0, k"),
    ("params: {M: -1}\n", "params.M = -1 is not allowed; allowed: a number > 0 (Disk mass [kg]"),
    ("params: {m0: 0}\n", "params.m0 = 0 is not allowed; allowed: a number > 0"),
    ("params: {R: 0.0}\n", "params.R = 0.0 is not allowed; allowed: a number > 0 (Disk radius"),
    ("params: {k: -0.4}\n", "params.k = -0.4 is not allowed; allowed: a number >= 0 (Mass rate"),
    ("params: {g: 0}\n", "params.g = 0 is not allowed; allowed: a number > 0 (Gravitational"),
    ("params: {M: twenty}\n", 'params.M = "twenty" is not allowed; allowed: a number > 0'),
    ("params: {m0: .inf}\n", "params.m0 = .inf is not allowed; allowed: a finite number"),
    ("params: {v_r: .nan}\n", "params.v_r = .nan is not allowed; allowed: a finite number"),
    (
        "solver: {rtol: 1e-12}\n",
        'solver.rtol = "1e-12" is not allowed; allowed: a number >= 1e-13 and <= 1e-10 '
        "(Relative tolerance of the DOP853 integration [-]); YAML reads 1e-12 as text: "
        "write 1.0e-12",
    ),
    ("solver: {atol: 1.0e-6}\n", "solver.atol = 1e-06 is not allowed; allowed: a number >= 1e-13"),
    (
        "solver: {trajectory_points: 2.5}\n",
        "solver.trajectory_points = 2.5 is not allowed; allowed: an integer >= 11 and <= 200001",
    ),
    ("energies: []\n", "energies = [] is not allowed; allowed: a list of at least 1 distinct"),
    (
        "energies: [-10, 30]\n",
        'energies[0] = -10 is not allowed; allowed: a number > 0 and <= 1e+06 or "critical"',
    ),
    (
        "energies: [10, 10.0]\n",
        "energies = [10, 10.0] is not allowed; allowed: each value at most once "
        "(equal values: 10, 10.0)",
    ),
    ("energies: [10, Critical]\n", 'energies[1] = "Critical" is not allowed; allowed: a number'),
    (
        "energies: [10, '30']\n",
        'energies[1] = "30" is not allowed; allowed: a number > 0 and <= 1e+06 or "critical"; '
        "a number in quotes is text: write it without quotes",
    ),
    ("model: printed\n", 'model = "printed" is not allowed; allowed: one of "as_printed", "cons'),
    ("critical: {growth: 1.0}\n", "critical.growth = 1.0 is not allowed; allowed: a number > 1"),
    (
        "boundary: {q3_final_over_pi: 0}\n",
        "boundary.q3_final_over_pi = 0 is not allowed; allowed: a number other than 0",
    ),
    ("params: null\n", "params = null is not allowed; allowed: a mapping with the keys M, m0, k"),
    (
        "run: my study\n",
        'run = "my study" is not allowed; allowed: a string matching '
        "^[A-Za-z0-9][A-Za-z0-9._-]*$ (Name of this run: the paper's configuration is the run "
        "'paper'",
    ),
    (
        "params: {m0: 0.1, k: 5.0}\n",
        "energies[0] = 10 is not allowed; allowed: a number >= 1.86e+04 with params.m0 = 0.1 "
        "and params.k = 5 (no motion: the points' mass m0 - k t runs out at t = m0/k = 0.02 s, "
        "before the fastest possible arrival (>= 0.356 s at E0 = 10 J))",
    ),
    (
        "solver: {backend: C}\n",
        'solver.backend = "C" is not allowed; allowed: one of "auto", "native", "scipy" '
        "(Integrator of the shooting: native (DOP853 in C, needs a C compiler)",
    ),
    (
        "maps: {grids: {critical_energy: {axes: {x: {low: 0, high: 1, points: 2}}}}}\n",
        'maps.grids.critical_energy.axes: the name "x" is not allowed; allowed: one of "M", '
        '"m0", "k", "v_r", "R", "g", "a"',
    ),
    (
        "maps: {grids: {critical_energy: {axes: {R: {low: -0.1, high: 0.8, points: 21}}}}}\n",
        "maps.grids.critical_energy.axes.R.low = -0.1 is not allowed; allowed: a number > 0 "
        "(Disk radius [m]",
    ),
    (
        "maps: {grids: {critical_energy: {axes: {k: {low: 0.5, high: 0.5, points: 20}}}}}\n",
        "maps.grids.critical_energy.axes.k.high = 0.5 is not allowed; allowed: a number > low "
        "= 0.5 (points = 20)",
    ),
    (
        "maps: {grids: {t: {quantity: tf, models: [consistent], energies: [],"
        " axes: {k: {low: 0, high: 1, points: 3}}}}}\n",
        "maps.grids.t.energies = [] is not allowed; allowed: at least one energy [J] for a map "
        "of t_f (quantity: tf)",
    ),
    (
        "maps: {grids: {my map: {quantity: E0c, models: [consistent], energies: [],"
        " axes: {k: {low: 0, high: 1, points: 3}}}}}\n",
        'maps.grids: the name "my map" is not allowed; allowed: a string matching',
    ),
    (
        "maps: {grids: {critical_energy: {axes: {k: {low: 0.1, high: 1.0, points: 0}}}}}\n",
        "maps.grids.critical_energy.axes.k.points = 0 is not allowed; allowed: an integer >= 1",
    ),
]

#: Tried through snakemake too: one of each kind of problem (an unknown key, text for a
#: number, YAML's reading of 1e-12, a repeated value, a semantic check, a non-finite number,
#: a physical bound the configuration alone breaks;
#: a bound and an unknown word are in test_workflow_reports_every_problem_at_once). Every case
#: goes through settings.check, which the workflow calls; a run of snakemake costs 3-4 s of
#: CPU, which the CI budget of make test counts.
THROUGH_WORKFLOW_KEYS = (
    "energy: [10]\n",
    "params: {M: twenty}\n",
    "solver: {rtol: 1e-12}\n",
    "energies: [10, 10.0]\n",
    "boundary: {q3_final_over_pi: 0}\n",
    "params: {m0: .inf}\n",
    "params: {m0: 0.1, k: 5.0}\n",
    "maps: {grids: {critical_energy: {axes: {R: {low: -0.1, high: 0.8, points: 21}}}}}\n",
)
THROUGH_WORKFLOW = [case for case in BAD_OVERRIDES if case[0] in THROUGH_WORKFLOW_KEYS]

#: (dotted key removed from config/config.yaml, the line the message must contain).
MISSING = [
    ("params.g", "params.g is missing; required: a number > 0 (Gravitational acceleration"),
    ("solver", "solver is missing; required: a mapping with the keys rtol, atol"),
]
#: A whole section missing goes through snakemake (a missing key of a section is the same path).
MISSING_THROUGH_WORKFLOW = [case for case in MISSING if case[0] == "solver"]


def merged(base: dict, override: dict) -> dict:
    """What Snakemake does with --configfile: nested mappings are updated key by key."""
    out = copy.deepcopy(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = value
    return out


def without(config: dict, dotted: str) -> dict:
    out = copy.deepcopy(config)
    *parents, last = dotted.split(".")
    node = out
    for key in parents:
        node = node[key]
    del node[last]
    return out


def problems_of(config: dict) -> list[str]:
    with pytest.raises(ConfigError) as info:
        check(config, SCHEMA)
    return info.value.problems


def mentions(problems: list[str], expected: str) -> bool:
    """Whether one of the problem lines starts with (or contains, for hints) ``expected``."""
    return any(expected in line for line in problems)


@pytest.fixture(scope="module")
def repo(tmp_path_factory) -> Path:
    return copy_repo(tmp_path_factory.mktemp("config_errors"))


def reports_all(batch: list[tuple[str, str]]) -> bool:
    """Whether settings.check, on the default config with every override of ``batch`` merged
    in, reports the expected line of each."""
    override = {}
    for text, _ in batch:
        override = merged(override, yaml.safe_load(text))
    try:
        check(merged(DEFAULT, override), SCHEMA)
    except ConfigError as error:
        return all(mentions(error.problems, expected) for _, expected in batch)
    return False


def batches(cases: list[tuple[str, str]]) -> list[list[tuple[str, str]]]:
    """The bad overrides merged into as few config files as settings.check allows: a batch
    takes an override while the merged file still reports the line of every override in it
    (check reports every problem of the schema at once, but its later checks, finite numbers
    and the physics, run only on a config the schema accepts; overrides of one key do not
    merge). Each run of snakemake costs 3-4 s of CPU, which the time of make test counts."""
    found: list[list[tuple[str, str]]] = []
    for case in cases:
        batch = next((b for b in found if reports_all([*b, case])), None)
        if batch is None:
            found.append([case])
        else:
            batch.append(case)
    return found


@pytest.fixture(scope="module")
def rejections(repo, tmp_path_factory) -> dict:
    """``snakemake -n`` on the bad configurations (merged into :func:`batches`), two at a time
    (parsing is serial): override or dotted key -> (repo, the run that had to reject it)."""
    runs, of = {}, {}
    for i, batch in enumerate(batches(THROUGH_WORKFLOW)):
        text = "".join(f"# {override}" for override, _ in batch)
        override = {}
        for part, _ in batch:
            override = merged(override, yaml.safe_load(part))
        text += yaml.safe_dump(override, sort_keys=False)
        runs[i] = (repo, ["-n", "--configfile", write_config(repo, text, f"bad{i}.yaml")])
        of.update({part: i for part, _ in batch})
    for dotted, _ in MISSING_THROUGH_WORKFLOW:
        other = copy_repo(tmp_path_factory.mktemp("missing"))
        config = yaml.safe_dump(without(DEFAULT, dotted), sort_keys=False)
        (other / "config" / "config.yaml").write_text(config)
        runs[dotted] = (other, ["-n"])
        of[dotted] = dotted
    with ThreadPoolExecutor(max_workers=2) as pool:
        done = {key: pool.submit(snakemake, where, *args) for key, (where, args) in runs.items()}
        procs = {key: (runs[key][0], future.result()) for key, future in done.items()}
    return {key: procs[run] for key, run in of.items()}


def test_bad_overrides_go_through_the_workflow_in_few_runs():
    """Three runs of snakemake, not one per override: the schema's problems in one file, the
    semantic checks' in another, the physical bounds (checked only on a config that passes
    both) in a third (:func:`batches`)."""
    assert len(batches(THROUGH_WORKFLOW)) == 3
    assert sum(len(b) for b in batches(THROUGH_WORKFLOW)) == len(THROUGH_WORKFLOW)


def assert_rejected(run, expected: str) -> None:
    repo, proc = run
    assert proc.returncode != 0
    assert "Invalid configuration" in proc.stderr
    assert f"  - {expected}" in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    assert "File " not in proc.stdout + proc.stderr
    assert not (repo / "results").exists()


# -- through the workflow --------------------------------------------------------------------


@pytest.mark.workflow
@pytest.mark.parametrize(("override", "expected"), THROUGH_WORKFLOW)
def test_workflow_rejects_bad_override(rejections, override, expected):
    assert_rejected(rejections[override], expected)


@pytest.mark.workflow
@pytest.mark.parametrize(("dotted", "expected"), MISSING_THROUGH_WORKFLOW)
def test_workflow_names_missing_key(rejections, dotted, expected):
    assert_rejected(rejections[dotted], expected)


@pytest.mark.workflow
def test_workflow_reports_every_problem_at_once(repo):
    config = write_config(repo, "params: {M: -1, R: 0}\nmodel: printed\n", "bad.yaml")
    proc = snakemake(repo, "-n", "--configfile", config)
    assert "Invalid configuration (3 problems):" in proc.stderr
    for key in ("params.M = -1", "params.R = 0", 'model = "printed"'):
        assert key in proc.stderr


@pytest.mark.workflow
def test_workflow_reads_lists_and_mappings_given_with_config(repo):
    """--config 'energies=[45,120]' solves 45 J and 120 J (Snakemake hands over ["45", "120"])."""
    proc = snakemake(repo, "-n", "--config", "energies=[45,120]", "solver={trajectory_points: 101}")
    assert proc.returncode == 0, proc.stderr
    assert "Invalid configuration" not in proc.stderr
    for case in ("45", "120"):
        assert f"results/cases/E0={case}/solution.json" in proc.stdout
    bad = snakemake(repo, "-n", "--config", "energies=[45,-1]")
    assert_rejected(
        (repo, bad),
        'energies[1] = -1 is not allowed; allowed: a number > 0 and <= 1e+06 or "critical"',
    )
    assert "quotes" not in bad.stderr


@pytest.mark.workflow
def test_workflow_accepts_good_override(repo):
    config = write_config(repo, "energies: [90, 150, 250, 12.5, critical]\n", "ok.yaml")
    proc = snakemake(repo, "-n", "--configfile", config)
    assert proc.returncode == 0, proc.stderr
    assert "Invalid configuration" not in proc.stderr


# -- settings.check directly -----------------------------------------------------------------


def test_default_config_passes():
    check(DEFAULT, SCHEMA)


@pytest.mark.parametrize(("override", "expected"), BAD_OVERRIDES)
def test_check_rejects_bad_override(override, expected):
    assert mentions(problems_of(merged(DEFAULT, yaml.safe_load(override))), expected)


@pytest.mark.parametrize(("dotted", "expected"), MISSING)
def test_check_names_missing_key(dotted, expected):
    assert mentions(problems_of(without(DEFAULT, dotted)), expected)


@pytest.mark.parametrize(
    ("override", "expected"),
    [
        ("energies: 10", "energies = 10 is not allowed; allowed: a list of"),
        (
            "energies: [.inf]",
            "energies[0] = .inf is not allowed; allowed: a number > 0 and <= 1e+06",
        ),
        ("energies: [2.0e+6]", "energies[0] = 2000000.0 is not allowed"),
        ("energies: [10, critical, critical]", 'equal values: "critical", "critical"'),
        ("energies: [true]", "energies[0] = true is not allowed"),
        ("params: {M: true}", "params.M = true is not allowed; allowed: a number > 0"),
        ("params: {m0: 1.0e+400}", "params.m0 = .inf is not allowed; allowed: a finite number"),
        ("solver: {trajectory_points: 5}", "solver.trajectory_points = 5 is not allowed"),
        ("solver: {rtol: 1.0e-15}", "solver.rtol = 1e-15 is not allowed"),
        ("critical: {growth: 3}", "critical.growth = 3 is not allowed; allowed: a number > 1 and"),
        ("critical: {search_start: 0}", "critical.search_start = 0 is not allowed"),
        ("critical: {search_start: 2.0e+4}", "critical.search_start = 20000.0 is not allowed"),
        ("boundary: {q2_final: x}", 'boundary.q2_final = "x" is not allowed; allowed: a number'),
        ("solver: {rtol: 5E-12}", "YAML reads 5E-12 as text: write 5.0e-12"),
        ("energies: [2e6]", "YAML reads 2e6 as text: write 2.0e+6"),
        ("energies: [1.0e6]", "YAML reads 1.0e6 as text: write 1.0e+6"),
        ("energies: ['1.0e+6']", "a number in quotes is text: write it without quotes"),
        ("model: {name: consistent}", 'model = {name: "consistent"} is not allowed; allowed: one'),
    ],
)
def test_check_rejects_more(override, expected):
    assert mentions(problems_of(merged(DEFAULT, yaml.safe_load(override))), expected)


@pytest.mark.parametrize("text", ["1e3", "1E+3", "1.5e3", ".5e3", "2e-1", "7.0E2"])
def test_the_yaml_hint_is_a_number_yaml_reads(text):
    """The form the hint advises reads back in PyYAML (YAML 1.1) as the number meant."""
    (problem,) = problems_of(merged(DEFAULT, {"energies": [text]}))
    advised = problem.rpartition("write ")[2]
    assert yaml.safe_load(advised) == float(text)
    assert isinstance(yaml.safe_load(advised), float)


def test_check_lists_each_problem_once():
    problems = problems_of(merged(DEFAULT, {"params": {"M": -1, "mass": 1, "k": -1}}))
    assert len(problems) == len(set(problems)) == 3


def test_semantic_checks_wait_for_the_schema():
    """A value of the wrong type is reported by the schema only, not again as non-finite."""
    assert problems_of(merged(DEFAULT, {"params": {"M": "x", "R": float("inf")}})) == [
        'params.M = "x" is not allowed; allowed: a number > 0 (Disk mass [kg], eq. (40))'
    ]


@pytest.mark.parametrize(
    "override",
    [
        {"params": {"k": 0}},  # constant mass
        {"params": {"v_r": 0}},  # no thrust
        {"boundary": {"q3_final_over_pi": -0.5}},  # rotation the other way
        {"energies": [203.5, 250, "critical"]},  # above the critical energy: accepted
        {"energies": [1.0e-3, 1.0e6]},
        {"model": "consistent"},
    ],
)
def test_check_accepts_meaningful_configs(override):
    check(merged(DEFAULT, override), SCHEMA)


@pytest.mark.parametrize("section", list(DEFAULT))
def test_check_names_every_missing_section(section):
    """The schema requires every section (it used to lack sweep)."""
    assert mentions(problems_of(without(DEFAULT, section)), f"{section} is missing; required: ")


def given_with_config(*entries: str) -> tuple[dict, dict]:
    """(the merged configuration, the overrides), as Snakemake makes them from --config."""
    from snakemake.cli import parse_config
    from snakemake.utils import update_config

    overrides = parse_config(list(entries))
    config = copy.deepcopy(DEFAULT)
    update_config(config, overrides)
    return config, overrides


@pytest.mark.parametrize(
    ("entries", "dotted", "expected"),
    [
        (["energies=[45,120]"], "energies", [45, 120]),
        (["energies=[45, 12.5, critical]"], "energies", [45, 12.5, "critical"]),
        (["params={M: 30, k: 0}"], "params.M", 30),
        (["params={M: 30, k: 0}"], "params.k", 0),
        (["params={M: 30}"], "params.m0", 10.0),  # the rest of the section is kept
        (["solver={trajectory_points: 101}"], "solver.trajectory_points", 101),
        (["solver={rtol: 1.0e-13}"], "solver.rtol", 1.0e-13),
        (["study={k: [0, 0.5]}"], "study.k", [0, 0.5]),
        (["model=consistent"], "model", "consistent"),
        (["energies=[45,'x: y']"], "energies", [45, "x: y"]),  # never a mapping from a word
    ],
)
def test_command_line_values_read_as_in_a_file(entries, dotted, expected):
    config, overrides = given_with_config(*entries)
    read_command_line(config, overrides)
    node = config
    for part in dotted.split("."):
        node = node[part]
    assert node == expected and type(node) is type(expected)


def test_command_line_values_are_checked_as_from_a_file():
    config, overrides = given_with_config("energies=[45,120]", "params={M: 30}")
    assert config["energies"] == ["45", "120"]  # what Snakemake hands over
    read_command_line(config, overrides)
    check(config, SCHEMA)
    config, overrides = given_with_config("energies=[45,-1]", "solver={rtol: 1e-12}")
    read_command_line(config, overrides)
    problems = problems_of(config)
    assert mentions(problems, "energies[1] = -1 is not allowed; allowed: a number > 0")
    assert mentions(problems, "YAML reads 1e-12 as text: write 1.0e-12")  # as in a file
    assert not mentions(problems, "quotes")


def test_report_has_no_traceback_and_names_the_docs():
    text = report(ConfigError(["a is missing", "b = 1 is not allowed"]))
    assert text.splitlines() == [
        "Invalid configuration (2 problems):",
        "  - a is missing",
        "  - b = 1 is not allowed",
        "Every key is documented in workflow/schemas/config.schema.yaml and config/README.md.",
    ]


def test_case_keys_are_stable():
    assert [case_key(e) for e in (10, 10.0, 203.5, 1e-3, "critical")] == [
        "10",
        "10",
        "203.5",
        "0.001",
        "critical",
    ]


def test_energy_above_critical_is_solved_and_flagged(compiled, params):
    """Accepted by the config; the solution sidecar says above_critical with a warning.

    E0c = 203.3218828 J (critical_energy.json of the default run): 201 J is below, 210 J above.
    """
    from brachistochrone.api import solve
    from brachistochrone.postprocess.extrema import unilateral_constraint

    def constraint_check(case, result, compiled, params):
        return unilateral_constraint(result, compiled, params, at_critical=case == "critical")

    check(merged(DEFAULT, {"energies": [201, 210]}), SCHEMA)
    solved = {E0: solve(E0, params, compiled=compiled, n_points=11) for E0 in (201.0, 210.0)}
    below = constraint_check("201", solved[201.0], compiled, params)
    above = constraint_check("210", solved[210.0], compiled, params)
    assert below["above_critical"] is False and below["warnings"] == []
    assert below["F_N_min"] > 0
    assert above["above_critical"] is True and above["F_N_min"] < 0
    assert "E0 = 210 J is above the critical energy of model as_printed" in above["warnings"][0]
    assert 0 < above["t_F_N_min"] < solved[210.0].tf
    # At the critical case itself the sign of min F_N is noise: never flagged.
    assert constraint_check("critical", solved[210.0], compiled, params)["above_critical"] is False
