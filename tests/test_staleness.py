"""Nothing stale: an edited package module or a changed parameter re-runs exactly its dependants.

Each rule's ``package`` input is the set of package modules its script imports, transitively
(``package_sources`` in ``workflow/rules/common.smk``, computed by
:mod:`brachistochrone.pipeline.deps`). Checked here three ways: every rule declares it for its
own script; the static closure equals the modules Python actually loads; and on a finished run,
``snakemake -n`` after an edit plans exactly the rules whose closure holds the edited module
(and what is downstream of them), and after a changed parameter exactly the rules receiving it.
"""

from __future__ import annotations

import ast
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from sandbox import ROOT, SMALL_CONFIG, planned_jobs, snakemake, write_config

from brachistochrone.pipeline.deps import DependencyError, package_sources

SCRIPTS = sorted((ROOT / "workflow" / "scripts").glob("*.py"))


def closure(script) -> list[str]:
    """package_sources of a script, as paths relative to the repository."""
    found = package_sources(ROOT / script, ROOT / "src" / "brachistochrone")
    return sorted(str(Path(p).relative_to(ROOT)) for p in found)


def rules() -> dict[str, dict]:
    """Rule name -> its file, script name and the argument of its package_sources input."""
    found = {}
    for path in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        for block in re.split(r"(?m)^(?=rule \w+:)", path.read_text())[1:]:
            name = re.match(r"rule (\w+):", block).group(1)
            script = re.search(r'\n    script:\n\s+"\.\./scripts/([\w.]+)"', block)
            package = re.search(r'package=package_sources\("([\w.]+)"\)', block)
            found[name] = {
                "file": path.name,
                "script": script and script.group(1),
                "package": package and package.group(1),
                "uses_PACKAGE": "PACKAGE" in block,
            }
    return found


def rules_importing(module: str) -> set[str]:
    """Rules whose script's closure contains ``src/brachistochrone/<module>``."""
    target = f"src/brachistochrone/{module}"
    with_scripts = {n: r for n, r in rules().items() if r["script"]}
    return {
        n for n, r in with_scripts.items() if target in closure(f"workflow/scripts/{r['script']}")
    }


def test_every_script_rule_declares_the_imports_of_its_own_script():
    table = rules()
    assert {"derive", "solve", "table1", "provenance", "manifest"} <= set(table)
    for name, rule in table.items():
        if rule["script"] is None:
            continue
        where = f"rule {name} ({rule['file']})"
        assert not rule["uses_PACKAGE"], f"{where}: use package_sources(script), not PACKAGE"
        assert rule["package"] == rule["script"], (
            f'{where}: input package=package_sources("{rule["script"]}") expected, '
            f"found {rule['package']!r}"
        )


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_static_closure_is_what_python_imports(script):
    """Execute the script's imports in a fresh interpreter; compare the modules loaded."""
    tree = ast.parse(script.read_text())
    imports = [ast.unparse(n) for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    code = "\n".join(
        [
            "import sys",
            *imports,
            "for m in sorted(sys.modules.values(), key=str):",
            "    f = getattr(m, '__file__', None) or ''",
            "    if m.__name__.split('.')[0] == 'brachistochrone': print(f)",
        ]
    )
    loaded = subprocess.run(
        [sys.executable, "-c", code],
        cwd=ROOT,
        env={"PYTHONPATH": str(ROOT / "src"), "PATH": ""},
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    runtime = sorted(str(Path(f).resolve().relative_to(ROOT)) for f in loaded)
    # The static closure also holds the imports made inside functions (loaded when the task
    # runs, not at import), so it may be larger; it must never miss a module Python loads.
    missing = set(runtime) - set(closure(script.relative_to(ROOT)))
    assert not missing, f"{script.name} loads {sorted(missing)} that its package input lacks"


def test_closure_refuses_lazily_loaded_names(tmp_path):
    script = tmp_path / "s.py"
    script.write_text("from brachistochrone import solve\n")
    with pytest.raises(DependencyError, match="import it from the module that defines it"):
        package_sources(script, ROOT / "src" / "brachistochrone")


def test_closure_of_a_script_without_package_imports_is_empty(tmp_path):
    script = tmp_path / "s.py"
    script.write_text("import json\nfrom pathlib import Path\n")
    assert package_sources(script, ROOT / "src" / "brachistochrone") == []


# -- on a finished run -----------------------------------------------------------------------


@pytest.fixture
def finished(small_run, tmp_path):
    """A copy of the finished small run (sources, results and Snakemake's metadata)."""
    repo = tmp_path / "repo"
    shutil.copytree(small_run, repo, symlinks=True)
    return repo


def plan(repo, config_text: str = SMALL_CONFIG) -> tuple[dict, str]:
    config = write_config(repo, config_text)
    proc = snakemake(repo, "-n", "--configfile", config)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    return planned_jobs(out), out


def triggered_by(jobs: dict, reason: str) -> set[str]:
    return {rule for rule, reasons in jobs.items() if any(reason in r for r in reasons)}


def edit(repo, module: str) -> None:
    path = repo / "src" / "brachistochrone" / module
    comment = (
        "/* edited by test_staleness */" if path.suffix == ".c" else "# edited by test_staleness"
    )
    path.write_text(path.read_text() + f"\n{comment}\n")


def assert_rest_is_downstream(jobs: dict, direct: set) -> None:
    """Every other planned job re-runs because an input is re-made, never on its own account,
    except the provenance record: an edit of a tracked file makes the git tree dirty, which
    the record states (its parameters change); it also reads the configured model's generated
    code (to state the backend "auto" resolves to), so a re-derived model re-makes it too."""
    for rule in set(jobs) - direct - {"provenance"}:
        assert all("updated by another job" in r for r in jobs[rule]), (rule, jobs[rule])
    if "provenance" not in direct:
        reasons = jobs.get("provenance", [])
        assert all("Params have changed" in r or "updated by another job" in r for r in reasons)


# That the finished run itself plans nothing is test_integrity's
# test_an_untouched_run_reports_nothing (one dry run of the small run for both).


@pytest.fixture(scope="module")
def dag_rules(small_run) -> set[str]:
    """Rules with jobs in the small run's DAG: those its clean run executed, read from its
    Snakemake log (the first there; a ``--forceall`` dry run would list the same jobs)."""
    log = min((small_run / ".snakemake" / "log").glob("*.snakemake.log"))
    found = set(planned_jobs(log.read_text()))
    assert {"derive", "solve", "table1", "manifest"} <= found, sorted(found)
    return found


@pytest.mark.parametrize(
    ("module", "must", "must_not"),
    [
        ("audit/table1.py", {"table1", "compare_table1"}, {"derive", "solve"}),
        ("audit/variants.py", {"variants"}, {"derive", "solve", "table1"}),
        ("symbolic/document.py", {"derive"}, set()),
        ("postprocess/kinematics.py", {"solve"}, {"derive"}),
        ("pipeline/figures.py", {"fig2_controls", "fig6_centrodes"}, {"solve", "analysis"}),
        ("numeric/dop853.c", {"derive", "solve", "analysis"}, set()),
    ],
)
@pytest.mark.workflow
def test_edited_module_reruns_exactly_its_dependants(finished, dag_rules, module, must, must_not):
    """Planned: every rule importing the module, what is downstream of them; nothing else."""
    edit(finished, module)
    jobs, out = plan(finished)
    importing = rules_importing(module)
    assert must <= importing and not (must_not & importing)
    assert importing & dag_rules <= set(jobs), out[-3000:]
    direct = triggered_by(jobs, f"Updated input files: src/brachistochrone/{module}")
    assert direct and direct <= importing, out[-3000:]
    assert_rest_is_downstream(jobs, direct)
    assert not (must_not & set(jobs))


@pytest.mark.workflow
def test_an_edited_paper_system_rederives_the_consistent_tree_and_rolls_both(finished):
    """The consistent model's equations are derived from config/systems/paper.yaml (an input
    of its derive job); eq. (18) as printed is typed in, so its tree does not derive from the
    file. Both trees roll the file's body (an input of every realization job), and every
    record of a solve names the file (its SHA-256, a param of the rules solve and
    critical_energy), so both trees solve again."""
    path = finished / "config" / "systems" / "paper.yaml"
    path.write_text(path.read_text() + "\n# edited by test_staleness\n")
    jobs, out = plan(finished)
    direct = triggered_by(jobs, "Updated input files: config/systems/paper.yaml")
    # derivation_facts (the erratum's facts of the derivation) and realization read the file
    # too; Snakemake names the file as a realization job's reason only where no solve it
    # reads is re-made first, which here every one is
    assert "derive" in direct and len(jobs["derive"]) == 1, out[-3000:]
    assert direct <= {"derive", "realization", "derivation_facts"}, out[-3000:]
    assert "realization" in jobs, out[-3000:]
    # every record of a solve names its system, the file's SHA-256 (a param of the rules)
    named = triggered_by(jobs, "Params have changed") - {"provenance"}
    assert named == {"solve", "critical_energy"}, out[-3000:]
    assert_rest_is_downstream(jobs, direct | named)


@pytest.mark.workflow
def test_module_only_the_workflow_imports_reruns_no_computation(finished):
    """deps.py runs at parse time only (it computes the inputs); no job's output uses it."""
    edit(finished, "pipeline/deps.py")
    jobs, out = plan(finished)
    assert set(jobs) == {"provenance", "manifest"}, out[-2000:]  # the tree is now dirty
    assert_rest_is_downstream(jobs, set())


@pytest.mark.workflow
def test_changed_solver_parameter_reruns_the_solves(finished):
    jobs, out = plan(
        finished, SMALL_CONFIG.replace("trajectory_points: 201", "trajectory_points: 101")
    )
    direct = triggered_by(jobs, "Params have changed")
    assert direct == {"solve", "provenance"}, out[-3000:]
    assert "derive" not in jobs
    assert_rest_is_downstream(jobs, direct)


@pytest.mark.workflow
def test_changed_unused_parameter_reruns_only_the_provenance(finished):
    """The study grid reaches no job of the default run but the record's hash."""
    jobs, out = plan(finished, SMALL_CONFIG + "study: {energies: [60, 150], k: [0.2, 0.3]}\n")
    assert triggered_by(jobs, "Params have changed") == {"provenance"}, out[-3000:]
    assert set(jobs) == {"provenance", "manifest"}
