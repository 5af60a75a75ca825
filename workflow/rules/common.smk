# Load and validate the configuration; name the result folders and the package sources.
#
# A rejected configuration ends the run before any job, with one line per violation naming
# key, value and what is allowed (brachistochrone.settings.validate.report), printed to
# stderr by sys.exit. An exception raised here would print as "<Error> in file common.smk,
# line N:" plus traceback lines of the package, which is not a message for a user.
import copy
import os
import re
import sys
from pathlib import Path

import yaml
from snakemake.utils import update_config

from brachistochrone.core import integrity
from brachistochrone.core import catalog, run_plan
from brachistochrone.core.cases import CRITICAL, OWN_CRITICAL, case_key, cases
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.description import PRINTED
from brachistochrone.core.map_grid import chunk_count, map_axes
from brachistochrone.core.solver_setting import SolverSetting
from brachistochrone.pipeline.deps import package_sources as _closure
from brachistochrone.pipeline.summary import run_summary
from brachistochrone.settings import validate as settings
from brachistochrone.settings.schema import load as load_schema
from brachistochrone.settings.system import checked_run

#: The repository of this workflow, two folders above this file, found as the file is parsed:
#: what the workflow reads of its own (its defaults, the schema, the package sources, the
#: report captions, the printed Table 1) is read from here, also where it is a module of the
#: user's Snakefile (workflow/README.md, "The workflow as a module"). Not workflow.basedir: the
#: main Snakefile's folder, in a module the user's. What the workflow writes goes to the
#: working directory.
HOME = Path(str(workflow.current_basedir)).parents[1]


def own(relative):
    """A file of the workflow's own, ``relative`` to its repository, named as an input: as it
    is where the run is in the repository (relative to the working directory, as every other
    path), absolute where the working directory is another (a module)."""
    return str(relative) if HOME == Path.cwd() else str(HOME / relative)


#: The configuration's schema; the words and bounds of the paper's parameters are added from
#: config/systems/paper.yaml of the package's repository as it is read (settings.schema).
SCHEMA = HOME / "workflow" / "schemas" / "config.schema.yaml"


def _with_defaults(given):
    """The workflow's defaults (its config/config.yaml) with ``given`` merged over them, as
    Snakemake merges a --configfile; ``given`` itself is left as it is.

    In a module the root Snakefile's configfile is skipped and ``config`` is the user's, which
    may hold overrides only; in the repository itself it already holds every default, and this
    changes nothing."""
    merged = yaml.safe_load((HOME / "config" / "config.yaml").read_text())
    update_config(merged, copy.deepcopy(given))
    return merged


#: What the user set, in a config file or on the command line (in a module: the module's
#: config too), apart from the defaults: a system's parameters are the description's, with
#: only these in their place (brachistochrone.settings.system).
GIVEN = copy.deepcopy(dict(workflow.config_settings.overwrite_config))
if Path(str(workflow.basedir)).resolve() != HOME.resolve():
    _module_config = copy.deepcopy(config)
    update_config(_module_config, GIVEN)
    GIVEN = _module_config
config = _with_defaults(config)
# Lists and mappings given on the command line (--config energies=[45,120]) are read as a
# config file would read them (Snakemake splits them into strings).
settings.read_command_line(config, workflow.config_settings.config)
settings.read_command_line(GIVEN, workflow.config_settings.config)
try:
    # The system of the run (key `system`): the paper's, or a description of the user's,
    # whose parameters, model and energies are checked against the description.
    SYSTEM = checked_run(config, GIVEN, load_schema(SCHEMA), HOME, own)
except settings.ConfigError as error:
    sys.exit(settings.report(error))

MODEL = SYSTEM.main


def _departures(config):
    """The keys of system, params, boundary and model where the configuration is not the
    paper's."""
    if not SYSTEM.paper:
        return [("system", config["system"], DEFAULTS["system"])]
    found = []
    for section in ("params", "boundary"):
        found += [
            (f"{section}.{key}", value, DEFAULTS[section][key])
            for key, value in config[section].items()
            if value != DEFAULTS[section][key]
        ]
    if config["model"] != DEFAULTS["model"]:
        found.append(("model", config["model"], DEFAULTS["model"]))
    return found


# Runs apart. The paper's physics (params, boundary, model) is the run "paper", with the
# paper's paths; any other physics must name its own run (key `run`), which writes under
# results/runs/<run>/ and paper_figures/runs/<run>/. A run that changes only the model is
# named after it (the documented `--config model=consistent`).
RUN = config.get("run", DEFAULTS["run"])
DEPARTURES = _departures(config)
if RUN == "paper" and DEPARTURES:
    if [key for key, _v, _p in DEPARTURES] == ["model"]:
        RUN = MODEL
    else:
        changed = "; ".join(
            f"{k} = {v!r} (the paper's: {p!r})" for k, v, p in DEPARTURES
        )
        sys.exit(
            f"This configuration is not the paper's: {changed}. Give it a run name of its "
            "own, so that its results stay apart from the paper's: add `run: my-study` to "
            "your config file (or --config run=my-study); it then writes under "
            "results/runs/my-study/ and paper_figures/runs/my-study/."
        )
# The maps of a system of the user's are those it configures (its parameters and models are
# not the paper's, over which the default maps are): the target maps without one says how.
if (
    not SYSTEM.paper
    and "maps" in sys.argv[1:]
    and not (config["maps"]["grids"] or config["maps"]["curves"])
):
    sys.exit(SYSTEM.no_maps())
RESULTS = "results" if RUN == "paper" else f"results/runs/{RUN}"
FIGURES = "paper_figures" if RUN == "paper" else f"paper_figures/runs/{RUN}"
for folder in (RESULTS, FIGURES):
    if Path(folder).exists() and not os.access(folder, os.W_OK | os.X_OK):
        sys.exit(f"{folder}/ is not writable: the run cannot write its results there.")
# The physics of every job that solves: the paper's params and boundary, or a system's
# values by name (with its description as the job's input `system`, system_input).
PHYSICS = (
    dict(physical=config["params"], boundary=config["boundary"])
    if SYSTEM.paper
    else dict(values=SYSTEM.as_params())
)

# The solver setting of every solve of the run (brachistochrone.core.solver_setting): the param
# `solver` of each rule that shoots. Plain data (rtol, atol, backend), not the object, because
# Snakemake's params trigger compares only builtin values: a changed tolerance re-runs the
# jobs. Whatever rebuilds a stored solution takes the setting from its record instead.
SOLVER = SolverSetting.from_config(config["solver"]).as_config()
CASES = cases(config)
# The cases of Figure 6. One that is not among `energies` is solved for the figure alone
# (rules solve and analysis take any case key), so a configuration for Table 1 with other
# energies stays valid.
CENTRODE_CASES = [case_key(e) for e in config["figures"]["centrode_energies"]]

# The results of each model live in a tree of their own: the configured model's in RESULTS,
# each other one's (solved at the same energies, for the audit) in RESULTS/variants/<model>.
# Rules that make the same kind of output for either model take the tree as the wildcard
# {tree} and read the model off it (model_of). A system's models are those its description
# names (its derived equations, key `derived`, and the variants it declares): the paper's
# as_printed and consistent, a system of the user's often its derived equations alone.
TREES = {RESULTS: MODEL}
TREES.update({f"{RESULTS}/variants/{m}": m for m in SYSTEM.models[1:]})
#: The trees of the models other than the configured one (none for a system of one model).
OTHER_TREES = list(TREES)[1:]
#: The tree of each model, and that of the system's derived equations (the paper's: the
#: corrected paper's model, consistent).
TREE_OF = {m: tree for tree, m in TREES.items()}
DERIVED_TREE = TREE_OF[SYSTEM.description.derived]

# The direct method's multistart (target direct): its starts, seed, chunk and iteration cap.
MULTISTART = config["direct"]["multistart"]
# The printed model's bounded-control solves (target direct): bounds and energies (those among
# the run's energies, whose Table 1 t_f they are compared with); the model is eq. (18) as
# printed, in whichever tree it is (core.description.PRINTED).
BOUNDED = config["direct"]["bounded_control"]

# What the run makes (brachistochrone.core.catalog): every path of every rule is an entry of
# the catalog expanded for this run; the default target and the manifest are the catalog's
# list of the run's artifacts. The diff against the printed Table 1 is meaningful for the
# paper's physics only.
PLAN = run_plan.RunPlan(
    results=RESULTS,
    figures=FIGURES,
    trees=TREES,
    cases=tuple(CASES),
    centrode_cases=tuple(CENTRODE_CASES),
    compare=not DEPARTURES,
    paper_system=SYSTEM.paper,
    study_k=tuple(case_key(k) for k in config["study"]["k"]),
    study_cases=tuple(case_key(e) for e in config["study"]["energies"]),
    direct_models=tuple(sorted(SYSTEM.models)),
    direct_chunks=-(-MULTISTART["starts"] // MULTISTART["chunk"]),
    bounded_cases=(
        tuple(c for c in map(case_key, BOUNDED["energies"]) if c in CASES)
        if SYSTEM.paper
        else ()
    ),
    maps={
        name: (
            tuple(spec["models"]),
            chunk_count(
                map_axes(spec),
                config["maps"]["chunk_points"],
                tuple(SYSTEM.parameter_units()),
            ),
        )
        for name, spec in config["maps"]["grids"].items()
    },
    curves=tuple(config["maps"]["curves"]),
)
path, paths = PLAN.path, PLAN.paths


def log(name, where=RESULTS):
    """The log of a job: ``<where>/logs/<name>.log`` (``where``: the run's results, or a model
    tree ``{tree}``; ``name``: the rule's, with the job's wildcards)."""
    return f"{where}/logs/{name}.log"


def summary(failed=False):
    """The closing lines of this run (brachistochrone.pipeline.summary), from what is on disk:
    the root Snakefile's onsuccess and onerror print them, and so can a Snakefile that uses
    the workflow as a module (``replication.summary()``, the module named so; Snakemake runs
    no module's handlers)."""
    return run_summary(
        RUN, PLAN, failed=failed, system=None if SYSTEM.paper else SYSTEM.name
    )


def final_output(scopes=catalog.DEFAULT_SCOPES):
    """Every artifact of the run in ``scopes`` (the default target's), from the catalog."""
    return run_plan.artifacts(PLAN, scopes)


wildcard_constraints:
    tree="|".join(re.escape(tree) for tree in TREES),
    figtree="|".join(re.escape(folder) for folder in PLAN.figtrees),
    case=r"[^/]+",


def system_of(wildcards):
    """The system description a tree's equations are derived from: the run's system for its
    derived equations (the paper's: the model consistent), none for a variant it declares
    (as_printed: eq. 18 as printed, typed in)."""
    return SYSTEM.file if SYSTEM.description.is_derived(TREES[wildcards.tree]) else []


#: The description of a system of the user's, an input of every job that solves it (its
#: parameters and equations come from it); none in the paper's run, whose jobs take params
#: and boundary.
SYSTEM_INPUT = [] if SYSTEM.paper else SYSTEM.file


def model_of(wildcards):
    """The model whose results live in the tree of a job."""
    return TREES[wildcards.tree]


def paper_inputs(entry, cases="paper"):
    """An input function: ``entry`` for each case of the paper of the job's figure folder
    (``{figtree}``: the configured model's paper, or the other model's corrected one), or of
    its Figure 6 (``cases="centrodes"``)."""

    def inputs(wildcards):
        tree = PLAN.figtrees[wildcards.figtree]
        chosen = PLAN.paper_cases(tree) if cases == "paper" else CENTRODE_CASES
        return paths(entry, tree=[tree], case=chosen)

    return inputs


def realization_inputs(entry):
    """An input function: ``entry`` for the cases the realization figure of the job's folder
    shows: in the configured model's folder, both models' configured cases (side by side); in
    the other model's, its own paper's cases."""

    def inputs(wildcards):
        tree = PLAN.figtrees[wildcards.figtree]
        if tree == RESULTS:
            return paths(entry, tree=TREES, case=CASES)
        return paths(entry, tree=[tree], case=PLAN.paper_cases(tree))

    return inputs


def paper_category(kind):
    """The report's category of a figure folder's artifacts: ``kind`` ("Table 1",
    "Figures 2-6") for the configured model's paper, one category for the other's."""

    def category(wildcards):
        model = TREES[PLAN.figtrees[wildcards.figtree]]
        return kind if model == MODEL else f"The paper corrected ({model})"

    return category


MANIFEST = path(catalog.MANIFEST)

# Integrity: every job recorded what it wrote (brachistochrone.core.integrity). An artifact
# that is missing or differs from its record is named here and made again in this run, with
# everything made from it: Snakemake re-reads its options before it parses the Snakefile, so
# the run is restarted once with the damaged files added to --forcerun (in a dry run too,
# which then shows the repair it would make). BRACHISTOCHRONE_REPAIR marks the restart.
if workflow.is_main_process:
    DAMAGED = integrity.check(RESULTS, MANIFEST)
    if DAMAGED and "BRACHISTOCHRONE_REPAIR" not in os.environ:
        print(
            f"Integrity check of {RESULTS}/: {len(DAMAGED)} artifact(s) differ from what "
            "their rules wrote:",
            *(f"  {damage}" for damage in DAMAGED),
            "They are made again in this run, with everything made from them.",
            sep="\n",
            file=sys.stderr,
            flush=True,
        )
        forced = ["--forcerun", *(damage.path for damage in DAMAGED)]
        os.execve(
            sys.executable,
            [sys.executable, "-m", "snakemake", *sys.argv[1:], *forced],
            {**os.environ, "BRACHISTOCHRONE_REPAIR": "1"},
        )


def package_sources(script):
    """The `package` input of the rule running workflow/scripts/<script>.

    Exactly the package modules the script's task uses, transitively (read off the imports by
    brachistochrone.pipeline.deps), so editing a module re-runs the rules that use it and no
    other. Each script rule declares it (and passes parameters only through `params`), e.g.

        input:
            package=package_sources("solve.py"),
        ...
        script:
            "../scripts/solve.py"

    and names its software with `conda: "../envs/replication.yaml"` (for snakemake --lint).
    tests/test_staleness.py checks that each script rule uses its own script's name.
    """
    return _closure(Path(own("workflow/scripts")) / script, own("src/brachistochrone"))


def manifest_artifacts(wildcards):
    """What MANIFEST.sha256 lists: every artifact of the default target but itself (the
    catalog's list of the run, provenance included; not the logs)."""
    return [p for p in final_output() if p != MANIFEST]


def solve_extra_inputs(wildcards):
    """A case at a computed critical energy needs it: ``critical`` that of the configured model,
    also in the other model's tree, which the audit compares at the same energies;
    ``own_critical`` that of the tree's own model (row 7 of its corrected paper)."""
    if wildcards.case == CRITICAL:
        return {"critical": path(catalog.CRITICAL_ENERGY, tree=RESULTS)}
    if wildcards.case == OWN_CRITICAL:
        return {"critical": path(catalog.CRITICAL_ENERGY, tree=wildcards.tree)}
    return {}


def direct_inputs(wildcards):
    """The direct method's comparison, if this run has made the direct solves of its cases."""
    records = paths(catalog.DIRECT_RECORD, variant=PLAN.direct_models, case=CASES)
    if all(Path(p).is_file() for p in records):
        return {"direct": path(catalog.DIRECT_COMPARISON)}
    return {}


def printed_solution(wildcards):
    """The printed model's extremal at the bounded-control job's case: its tree's solution (at
    the printed model's own critical energy for ``critical``, ``own_critical`` in the other
    model's tree)."""
    tree = TREE_OF[PRINTED]
    case = wildcards.case
    if case == CRITICAL and tree != RESULTS:
        case = OWN_CRITICAL
    return path(catalog.SOLUTION, tree=tree, case=case)


def bounded_inputs(wildcards):
    """The printed model's bounded-control table, if this run has made its cases' solves."""
    chunks = PLAN.expand(catalog.DIRECT_BOUNDED_CASE)
    if chunks and all(Path(p).is_file() for p in chunks):
        return {"bounded": path(catalog.DIRECT_BOUNDED)}
    return {}


def extremal_trajectory(wildcards):
    """The indirect extremal of the job's model (``{variant}``) and case: the trajectory in the
    model's tree, solved at the same energy as the direct method's case."""
    return path(
        catalog.TRAJECTORY, tree=TREE_OF[wildcards.variant], case=wildcards.case
    )


def direct_extremals():
    """The indirect extremal of every model and case of the direct method: each solve's
    record in its model's tree, at the same energy as the direct method's case."""
    return [
        path(catalog.SOLUTION, tree=tree, case=case)
        for model in PLAN.direct_models
        for tree in TREES
        if TREES[tree] == model
        for case in CASES
    ]


def multistart_inputs(wildcards):
    """The multistart's verdicts, if this run has made every chunk of its starts."""
    if all(Path(p).is_file() for p in PLAN.multistart_chunks()):
        return {"multistart": path(catalog.DIRECT_MULTISTART_VERDICTS)}
    return {}


# The maps of config["maps"] (workflow/rules/maps.smk): each chunk's and curve's generated code.
MAPS = config["maps"]["grids"]
CURVES = config["maps"]["curves"]


def code_of(model):
    """The generated code of ``model``: from its tree (the configured model's or another's);
    none where the run has no such model (a system's run has no as_printed)."""
    tree = TREE_OF.get(model)
    return [] if tree is None else path(catalog.DERIVED_CODE, tree=tree)


def map_code(wildcards):
    """The generated code of the chunk's model."""
    return code_of(wildcards.model)


def curve_codes(wildcards):
    """The generated code of each model of the curve, in the configuration's order."""
    return [code_of(model) for model in CURVES[wildcards.curve]["models"]]
