"""The catalog of artifacts: every kind of file the pipeline makes, each written down once.

One :class:`Artifact` per kind holds its path pattern, its layout (:mod:`.layouts`: the
columns, or the JSON keys and their types, and where a value may be missing or unbounded) and
so its one checked reader (:meth:`Artifact.read`) and its one writer (:meth:`Artifact.write`),
and the scope in which a run makes it. Everything that names or reads an artifact takes it from
here: the rules (their inputs and outputs), the tasks, the manifest, the reports, ``make
verify`` and the tests. A module of data, hence longer than the others.

Path patterns. The placeholders are those of the workflow's wildcards: ``{results}`` and
``{figures}``, the two folders of a run (``results`` and ``paper_figures`` for the paper's run,
``results/runs/<run>`` and ``paper_figures/runs/<run>`` for another, see
:class:`.run_plan.RunPlan`); ``{tree}``, the results of one model inside them (``{results}``
for the configured model,
``{results}/variants/<model>`` for the other); ``{figtree}``, the figures of one model's paper
(``{figures}``, and ``{figures}/<model>`` for the other); ``{case}``, the key of an energy case
(:mod:`.cases`); ``{ext}`` of a figure (``pdf``, ``png``); ``{variant}`` (a model, in the
direct method's paths) and ``{k}`` (a mass rate, in the parameter study's).

Scopes. Each artifact says in which of a run's sets it exists (:data:`SCOPES`), so that the
list of a run's artifacts, its rule ``all`` and its manifest, is computed from the catalog
(:func:`.run_plan.artifacts`), never gathered rule by rule.

To add a kind of artifact: one entry here, one rule naming it, one task writing it.
"""

from __future__ import annotations

import re
import string
from dataclasses import dataclass

from . import integrity
from .layouts import (
    FLAG,
    INTEGER,
    REMEDY,
    TEXT,
    UNRECORDED_REMEDY,
    VERDICT,
    ArtifactError,
    Figure,
    MapTable,
    NumericTable,
    Record,
    RowTable,
    TextFile,
)
from .params import MODELS
from .solver_setting import RECORD_LAYOUT as _SOLVER_KEYS
from .state import REDUCED

#: The sets of a run in which an artifact exists, each with the wildcards it is expanded over
#: (:class:`.run_plan.RunPlan` says which cases each tree has): ``tree`` each model tree;
#: ``figtree`` each model's figure folder (its paper: Table 1, Figures 2-6); ``solved``,
#: ``analysed``, ``realized`` each case of each tree solved, analysed for the figures, rolled on its
#: centrodes; ``run`` once per run; ``paper_system`` once per run of the paper's system (its
#: two models side by side, and the paper's claims); ``compared`` once per run with the
#: paper's physics (the diff against the printed Table 1 and the reports built on it);
#: ``direct`` and ``study`` the
#: ``maps`` the targets of the same names; ``input`` and ``benchmark`` no run's.
SCOPES = ("tree", "figtree", "solved", "analysed", "realized", "run", "paper_system")
SCOPES += ("compared", "direct", "study", "maps", "input", "benchmark")
#: The scopes of a run's default target (rule ``all``) and of its manifest.
DEFAULT_SCOPES = ("tree", "figtree", "solved", "analysed", "realized", "run", "paper_system")
DEFAULT_SCOPES += ("compared",)


@dataclass(frozen=True)
class Artifact:
    """One kind of artifact: its path pattern, layout, scope and meaning."""

    name: str
    pattern: str
    layout: object
    scope: str
    about: str
    exts: tuple = ()  # a figure: one file per extension

    def read(self, path):
        """The artifact at ``path``, checked whole by its layout (``ArtifactError`` if not).

        The error's remedy follows the job's integrity record (:func:`.integrity.agreement`):
        "not what its rule wrote" only where the file differs from what its job wrote; a file
        that is what its job wrote is named with the rule, and the problem is the message (a
        rerun would make the same bytes); an input of the workflow is to be restored.
        """
        try:
            return self.layout.read(path)
        except ArtifactError as exc:
            if exc.remedy != REMEDY:
                raise
            raise self._explained(exc) from None

    def _explained(self, exc: ArtifactError) -> ArtifactError:
        if self.scope == "input":
            return exc.with_remedy(
                "it is an input of the workflow, not made by a rule: restore it (git checkout)"
            )
        state, rule = integrity.agreement(exc.path)
        if state == integrity.DIFFERS:
            return exc
        if state == integrity.AS_WRITTEN:
            return exc.with_remedy(f"this is what rule {rule} wrote, so a rerun makes the same")
        return exc.with_remedy(UNRECORDED_REMEDY)

    def write(self, path, data) -> None:
        """Write ``data`` (columns, rows, a record or text, by the layout) deterministically."""
        self.layout.write(path, data)

    def write_rows(self, path, rows) -> None:
        """Write a table from its rows."""
        self.layout.write_rows(path, rows)

    @property
    def columns(self) -> tuple:
        return self.layout.columns

    def columns_for(self, names) -> tuple:
        """The columns a table of this kind with the header ``names`` must have (those of
        the system's points included, where the layout has them)."""
        return self.layout.columns_for(names)

    @property
    def wildcards(self) -> tuple:
        return tuple(n for _t, n, _f, _c in string.Formatter().parse(self.pattern) if n)


#: Every artifact by name, in the order of the entries below.
ENTRIES: dict[str, Artifact] = {}


def _entry(name, pattern, layout, scope, about, exts=()) -> Artifact:
    if scope not in SCOPES:
        raise ValueError(f"catalog: {name}: unknown scope {scope!r}")
    ENTRIES[name] = Artifact(name, pattern, layout, scope, about, exts)
    return ENTRIES[name]


_CASE = "{tree}/cases/E0={case}"
_SOLUTION_KEYS = dict(case="text", E0="number", tf="number", p_final="list", success="flag")
_SOLUTION_KEYS.update(status="int", message="text", residuals="list", residual_norm="number")
_SOLUTION_KEYS.update(nit="int", nfev="int", params="object", F_N_min="number")
_SOLUTION_KEYS.update(t_F_N_min="number", above_critical="flag", warnings="list")
# Every record made from a solve, or from a stored solution rebuilt, and each run's provenance
# hold the solver setting it was made with (rtol, atol, backend, backend_used: .solver_setting).
_SOLUTION_KEYS.update(_SOLVER_KEYS)

# -- the derivation and the solved cases ----------------------------------------------------------

DERIVED_CODE = _entry(
    "derived_code", "{tree}/derivation/reduced.py", TextFile(), "tree",
    "the generated code of the model's singular-arc TPBVP (rule derive)",
)  # fmt: skip
DERIVATION = _entry(
    "derivation", "{tree}/derivation/derivation.md", TextFile(), "tree",
    "the derivation, eqs. (23)-(39), as a document",
)  # fmt: skip
#: What the derivation of the paper's disk shows about eqs. (4), (7), (17) and (37), each
#: read off the derived formulas (:mod:`brachistochrone.symbolic.facts`; the erratum's).
DERIVATION_FACTS = _entry(
    "derivation_facts", "{results}/derivation_facts.json",
    Record(dict(solution="text", trajectory="text", documents="object", case="text",
                E0="number", p_final="list", R="number", lambda3_solution="number",
                reduces_at_unit_R="flag", inertia="text", body_mass="text",
                inertia_ratio="number", uniform_disk_ratio="number", a33="text",
                a33_ratio="number", total_mass="text", metric_dt="text",
                metric_dq_nonzero="int", metric_dq_count="int",
                **{f"lambda3_final_{m}": "text" for m in MODELS},
                **{f"lambda3_at_case_{m}": "number" for m in MODELS})),
    "paper_system", "lambda3(t_f) of both models (eq. 37), the inertia of eq. (4) and the "
    "metric's derivatives (eqs. 7, 17), from the derivation",
)  # fmt: skip
SOLUTION = _entry(
    "solution", f"{_CASE}/solution.json", Record(_SOLUTION_KEYS), "solved",
    "one solved case: t_f, p(t_f), convergence and the unilateral-constraint check",
)  # fmt: skip
TRAJECTORY = _entry(
    "trajectory", f"{_CASE}/trajectory.csv", NumericTable(("t",) + REDUCED), "solved",
    "the case's extremal on a uniform grid of t",
)  # fmt: skip
CRITICAL_ENERGY = _entry(
    "critical", "{tree}/critical_energy.json",
    Record(dict(E0c="number", t_star="number", F_N_min="number", tf="number",
                p_final="list", params="object", **_SOLVER_KEYS)),
    "tree", "the critical energy, min_t F_N = 0 (Table 1's row 7)",
)  # fmt: skip

# -- the per-case tables behind Figures 2-6, and the realization ----------------------------------

REACTIONS = _entry(
    "reactions", f"{_CASE}/reactions.csv",
    NumericTable(("t", "u1", "u2", "u3", "F_T", "F_N", "mu", "base_speed"), infinite=("mu",)),
    "analysed", "controls (eqs. 15, 38), reactions (eq. 44) and the friction coefficient",
)  # fmt: skip
KELLEY = _entry(
    "kelley", f"{_CASE}/kelley.csv",
    NumericTable(("t", "K11", "K12", "K21", "K22", "eig_min", "eig_max", "eq39_sum")),
    "analysed", "Kelley's matrix (eq. 39) and its eigenvalues",
)  # fmt: skip
CENTRODES = _entry(
    "centrodes", f"{_CASE}/centrodes.csv",
    NumericTable(("t", "x_C", "y_C", "x_b", "y_b", "xi_r", "eta_r", "x_r0", "y_r0", "x_rf",
                  "y_rf"), points_at=3),
    "analysed", "paths of C and of the system's points (the paper's A, B); fixed (42) and "
    "moving (43) centrodes",
)  # fmt: skip
CASE_SUMMARY = _entry(
    "case_summary", f"{_CASE}/summary.json",
    Record(dict(case="text", E0="number", tf="number", p_final="list", F_N_min="number",
                t_F_N_min="number", kelley="object", grid="object", **_SOLVER_KEYS),
           nullable=("mu_at_F_N_min", "mu_max")),
    "analysed", "the scalars of one analysed case (an unbounded friction coefficient: null)",
)  # fmt: skip
#: ``F_T_extremal``, ``F_N_extremal``: eq. (44) on the extremal at the same rolling parameter.
ROLLED_MOTION = _entry(
    "rolled_motion", f"{_CASE}/realization.csv",
    NumericTable(("t", "sigma", "x_C", "y_C", "phi", "speed", "F_T", "F_N", "mu", "x_A", "y_A",
                  "x_B", "y_B", "F_T_extremal", "F_N_extremal"), infinite=("mu",)),
    "realized", "the disk rolled on the case's centrodes, per sample",
)  # fmt: skip
ROLLED_SUMMARY = _entry(
    "rolled_summary", f"{_CASE}/realization.json",
    Record(dict(model="text", case="text", E0="number", tf="number", outcome="text",
                detaches="flag", **_SOLVER_KEYS),
           nullable=("t_rolled", "rolled_minus_tf", "t_detach", "sigma_detach",
                     "mu_max_attached")),
    "realized", "the scalars of the rolled motion (a time that never comes: null)",
)  # fmt: skip

# -- the run's tables -----------------------------------------------------------------------------

TABLE1_COLUMNS = ("E0", "tf", "p1f", "p2f", "p3f")
TABLE1 = _entry(
    "table1", "{figtree}/table1.csv", NumericTable(TABLE1_COLUMNS, rising=False), "figtree",
    "Table 1 of each model, regenerated (rows in config order)",
)  # fmt: skip
TABLE1_MD = _entry("table1_md", "{figtree}/table1.md", TextFile(), "figtree", "Table 1, Markdown")
TABLE1_TEX = _entry("table1_tex", "{figtree}/table1.tex", TextFile(), "figtree", "Table 1, LaTeX")
#: A file of the workflow's own, its path relative to the repository, not to the working
#: directory (the rules name it by ``own()`` of workflow/rules/common.smk: in a module the
#: working directory is the user's).
PAPER_TABLE1 = _entry(
    "paper_table1", "config/paper/table1.csv",
    RowTable(("case",) + TABLE1_COLUMNS, kinds=dict.fromkeys(("case",) + TABLE1_COLUMNS, TEXT)),
    "input", "Table 1 as printed, each value the printed string",
)  # fmt: skip
TABLE1_VS_PAPER = _entry(
    "table1_vs_paper", "{results}/table1_vs_paper.csv",
    RowTable(("case", "cell", "paper", "regenerated", "last_digit_units", "verdict"),
             kinds=dict(case=TEXT, cell=TEXT, paper=TEXT, verdict=VERDICT), rowless=True),
    "compared", "Table 1 against the printed one, cell by cell",
)  # fmt: skip
CLAIMS = _entry(
    "claims", "{results}/claims.csv",
    RowTable(("claim", "paper", "evidence", "verdict", "where"),
             kinds=dict(claim=TEXT, paper=TEXT, evidence=TEXT, verdict=VERDICT, where=TEXT),
             empty=("where",)),
    "paper_system", "the paper's textual claims, checked",
)  # fmt: skip
_QUANTITIES = ("tf", "p1f", "p2f", "p3f")


def rel_diff_suffix(models, model: str) -> str:
    """The suffix of the columns of ``variants.csv`` that hold the relative difference of
    ``model`` against the first of ``models``: ``rel_diff`` where there are two models (the
    paper's), ``rel_diff_<model>`` where there are more."""
    return "rel_diff" if len(models) == 2 else f"rel_diff_{model}"


def variant_columns(models) -> tuple:
    """The columns of ``variants.csv`` after ``case`` and ``E0``: each quantity under each of
    ``models`` (in the order of their names), then the relative difference of each model
    after the first against the first (:func:`rel_diff_suffix`)."""
    diffs = [rel_diff_suffix(models, m) for m in models[1:]]
    return tuple(f"{q}_{s}" for q in _QUANTITIES for s in (*models, *diffs))


VARIANTS = _entry(
    "variants", "{results}/variants.csv",
    RowTable(("case", "E0") + variant_columns(MODELS), kinds=dict(case=TEXT)),
    "paper_system", "t_f and final velocities of both models per case",
)  # fmt: skip
TRANSVERSALITY = _entry(
    "transversality", "{results}/transversality.csv",
    RowTable(("model", "case", "E0", "p1_0", "p2_0", "p3_0", "v1_0", "v2_0", "v3_0", "grad1",
              "grad2", "grad3", "angle_deg", "residual", "tf_rate_tangential",
              "claim34_ratio_1", "claim34_ratio_2", "claim34_ratio_3", "verdict"),
             kinds=dict(model=TEXT, case=TEXT, verdict=VERDICT)),
    "run", "transversality (eqs. 28-34) at t0, every case of both models",
)  # fmt: skip
SWEEP = _entry(
    "sweep", "{tree}/sweep_energy.csv",
    NumericTable(("E0", "tf", "p1f", "p2f", "p3f", "min_F_N", "t_min_F_N", "max_friction",
                  "t_max_friction", "nit"), infinite=("max_friction",)),
    "tree", "each model's energy sweep up to its own critical energy",
)  # fmt: skip
REALIZATION = _entry(
    "realization", "{results}/realization.csv",
    RowTable(("model", "case", "E0", "tf", "t_rolled", "rolled_minus_tf", "max_position_error_m",
              "max_angle_error_rad", "min_F_N_rolled", "detaches"),
             kinds=dict(model=TEXT, case=TEXT, detaches=FLAG), nan=("t_rolled", "rolled_minus_tf")),
    "run", "the realization by centrodes, one row per model and case",
)  # fmt: skip

# -- what the digits of Table 1 pin down ------------------------------------------------------

SENSITIVITIES = _entry(
    "sensitivities", "{results}/sensitivities.csv",
    RowTable(("model", "case", "E0", "param", "d_tf", "d_p1f", "d_p2f", "d_p3f"),
             kinds=dict(model=TEXT, case=TEXT, param=TEXT)),
    "run", "d(t_f, p(t_f))/d(parameter) of every case of both models (SI units)",
)  # fmt: skip
#: One row per fitted parameter (``std`` inf where it enters a combination the table cannot
#: separate), then the combinations it pins down better than their parts (``M + 2 m0``).
PARAMETER_FIT = _entry(
    "parameter_fit", "{results}/parameter_fit.csv",
    RowTable(("param", "paper", "estimate", "std", "identifiable"),
             kinds=dict(param=TEXT, identifiable=FLAG), infinite=("std",)),
    "compared", "the parameters fitted to the printed Table 1, with their standard errors",
)  # fmt: skip
#: The singular directions of the fit's weighted Jacobian (relative changes of the parameters),
#: largest first: ``separable`` False for the combinations the table cannot tell apart.
PARAMETER_DIRECTIONS = _entry(
    "parameter_directions", "{results}/parameter_directions.csv",
    RowTable(("rank", "singular_value", "separable", "combination", "M", "m0", "k", "v_r", "R",
              "g", "a"), kinds=dict(rank=INTEGER, separable=FLAG, combination=TEXT)),
    "compared", "the combinations of the parameters Table 1 pins down, and those it does not",
)  # fmt: skip

# -- the figures ----------------------------------------------------------------------------------

_FIGURE = dict(layout=Figure(), scope="run", exts=("pdf", "png"))
_PAPER_FIGURE = dict(_FIGURE, scope="figtree")
FIG2 = _entry("fig2_controls", "{figtree}/fig2_controls.{ext}", about="Figure 2", **_PAPER_FIGURE)
FIG3 = _entry("fig3_reactions", "{figtree}/fig3_reactions.{ext}", about="Figure 3", **_PAPER_FIGURE)
FIG4 = _entry("fig4_friction", "{figtree}/fig4_friction.{ext}", about="Figure 4", **_PAPER_FIGURE)
FIG5 = _entry("fig5_kelley", "{figtree}/fig5_kelley.{ext}", about="Figure 5", **_PAPER_FIGURE)
FIG6 = _entry("fig6_centrodes", "{figtree}/fig6_centrodes.{ext}", about="Figure 6", **_PAPER_FIGURE)
#: Figures 2-6, in the paper's order.
PAPER_FIGURES = (FIG2, FIG3, FIG4, FIG5, FIG6)
SWEEP_FIGURE = _entry(
    "sweep_figure", "{figures}/sweep_energy.{ext}", about="the sweep against E0", **_FIGURE
)
PRINTED_VS_CORRECTED = _entry(
    "printed_vs_corrected", "{figures}/printed_vs_corrected.{ext}",
    about="the printed model against the consistent one over E0",
    **{**_FIGURE, "scope": "paper_system"},
)  # fmt: skip
#: In the configured model's folder with the other model's cases beside its own, for comparison.
REALIZATION_FIGURE = _entry(
    "realization_figure", "{figtree}/realization.{ext}", about="the rolled time laws",
    **_PAPER_FIGURE,
)  # fmt: skip

# -- the record of the run ------------------------------------------------------------------------

PROVENANCE = _entry(
    "provenance", "{results}/provenance.json",
    Record(dict(config="object", config_sha256="text", package="object", git="object",
                python="text", dependencies="object", **_SOLVER_KEYS)),
    "run", "what made the run's artifacts: config, versions, commit",
)  # fmt: skip
MANIFEST = _entry(
    "manifest", "{results}/MANIFEST.sha256", TextFile(), "run",
    "the SHA-256 of every artifact of the run (sha256sum -c)",
)  # fmt: skip

# -- the direct method (target direct) ------------------------------------------------------------

DIRECT_RECORD = _entry(
    "direct_record", "{results}/direct/{variant}/E0={case}.json",
    Record(dict(case="text", model="text", E0="number", tf="number", converged="flag",
                p_initial="list", p_final="list", mesh="list", params="object")),
    "direct", "one direct solve (Radau collocation + IPOPT, mesh refinement)",
)  # fmt: skip
#: The mesh refinement of one direct solve. The wall time of a level is not among its columns: it
#: differs between two runs of the same configuration, so it goes to the job's log (and the
#: benchmarks), never into an artifact. ``max_error`` is nan on a level whose local errors were
#: not estimated (IPOPT failed on it, or it was rejected), ``tf_change`` inf on the first.
DIRECT_MESH = _entry(
    "direct_mesh", "{results}/direct/{variant}/E0={case}_mesh.csv",
    RowTable(("level", "intervals", "tf", "tf_change", "max_error", "status", "iterations"),
             kinds=dict(level=INTEGER, intervals=INTEGER, status=TEXT, iterations=INTEGER),
             nan=("max_error",), infinite=("tf_change",)),
    "direct", "the mesh refinement of one direct solve, one row per level",
)  # fmt: skip
_COMPARE_COLUMNS = ("model", "case", "E0", "tf_direct", "tf_indirect", "tf_diff", "tf_rel_diff",
                    "p1f_diff", "p2f_diff", "p3f_diff", "p1_0_direct", "p2_0_direct",
                    "p3_0_direct", "p1_0_indirect", "p2_0_indirect", "p3_0_indirect",
                    "spin_share_initial", "control_work", "energy_after_first_interval",
                    "max_abs_control", "first_interval", "tf_impulsive_limit", "mesh_verdict",
                    "levels", "intervals", "verdict", "outcome")  # fmt: skip
#: ``verdict``: whether the direct t_f equals the indirect one within the direct method's
#: ``DIRECT_AGREE_TOL``; ``outcome``: which way it differs (``agrees``, ``direct shorter``,
#: ``direct longer``); ``mesh_verdict``: whether the direct t_f converged under refinement.
DIRECT_COMPARISON = _entry(
    "direct_comparison", "{results}/direct_vs_indirect.csv",
    RowTable(_COMPARE_COLUMNS,
             kinds=dict(model=TEXT, case=TEXT, mesh_verdict=VERDICT, levels=INTEGER,
                        intervals=INTEGER, verdict=VERDICT, outcome=TEXT),
             nan=("tf_impulsive_limit",)),
    "direct", "the direct method against the indirect extremals",
)  # fmt: skip
#: The multistart of the direct method (audit.multistart): one row per start of one chunk of
#: starts of one model and case. ``mesh``: the intervals N of the mesh the direct solve's
#: refinement ended on; ``tf`` on it, ``tf_fine`` on it bisected (2N), ``mesh_error`` their
#: difference; ``distance_to_extremal``: max over tau in [0, 1] of |q - q_extremal| over the
#: three coordinates (m for q1, q2, rad for q3). A failed start (``status`` failed, IPOPT's
#: statuses in ``ipopt``) has NaN numbers, but for ``tf`` and the distance where only the
#: bisected mesh failed (for the record; no verdict reads them).
_MULTISTART_LAYOUT = RowTable(
    ("model", "case", "start", "tf0", "mesh", "status", "tf", "tf_fine", "mesh_error",
     "distance_to_extremal", "iterations", "ipopt"),
    kinds=dict(model=TEXT, case=TEXT, start=INTEGER, mesh=INTEGER, status=TEXT,
               iterations=INTEGER, ipopt=TEXT),
    nan=("tf", "tf_fine", "mesh_error", "distance_to_extremal"),
)  # fmt: skip
DIRECT_MULTISTART_CHUNK = _entry(
    "direct_multistart_chunk", "{results}/direct/multistart/{variant}/E0={case}/chunk_{chunk}.csv",
    _MULTISTART_LAYOUT, "direct",
    "one chunk of the multistart of one model and case, solved in one job",
)  # fmt: skip
DIRECT_MULTISTART = _entry(
    "direct_multistart", "{results}/direct/multistart.csv", _MULTISTART_LAYOUT, "direct",
    "every start of the multistart of the direct method, both models, every case",
)  # fmt: skip
#: One row per model and case: the starts, how many failed, the best start (the lowest t_f of
#: those lower than the extremal's beyond their mesh error, else of the solved ones; -1 where
#: none solved), ``bound`` (by how much its t_f is below the extremal's, 0 if not), the limit
#: of impulsive controls where a start is lower (else NaN), the ``outcome`` and the sentence.
DIRECT_MULTISTART_VERDICTS = _entry(
    "direct_multistart_verdicts", "{results}/direct/multistart_verdicts.csv",
    RowTable(("model", "case", "E0", "tf_extremal", "starts", "failed", "best_start", "best_tf",
              "best_mesh_error", "best_distance", "bound", "tf_impulsive_limit", "outcome",
              "verdict"),
             kinds=dict(model=TEXT, case=TEXT, starts=INTEGER, failed=INTEGER,
                        best_start=INTEGER, outcome=TEXT, verdict=TEXT),
             nan=("best_tf", "best_mesh_error", "best_distance", "bound",
                  "tf_impulsive_limit")),
    "direct", "the multistart's verdict per model and case: is the extremal the minimum?",
)  # fmt: skip
# The printed model's minimum time under bounded controls (audit.bounded_control): one row per
# bound U of config["direct"]["bounded_control"] at one case, solved in one job; and every case's
# rows in one table. ``tf`` on the finest mesh of ``mesh`` intervals, ``mesh_error`` = |t_f(N) -
# t_f(N/2)|, ``status`` converged or mesh limit; ``tf_table1`` the printed model's extremal t_f
# at the case (its Table 1's, the same solve), ``tf_impulsive_limit`` the infimum of unbounded
# controls (solving.impulsive).
_BOUNDED_LAYOUT = RowTable(
    ("model", "case", "E0", "bound_N", "tf", "mesh", "mesh_error", "status", "tf_table1",
     "tf_impulsive_limit"),
    kinds=dict(model=TEXT, case=TEXT, mesh=INTEGER, status=TEXT),
)  # fmt: skip
DIRECT_BOUNDED_CASE = _entry(
    "direct_bounded_case", "{results}/direct/bounded_control/E0={case}.csv", _BOUNDED_LAYOUT,
    "direct", "the printed model's bounded-control t_f at one case, one row per bound",
)  # fmt: skip
DIRECT_BOUNDED = _entry(
    "direct_bounded", "{results}/direct/bounded_control.csv", _BOUNDED_LAYOUT, "direct",
    "the printed model's bounded-control t_f per case and bound, against Table 1's and the limit",
)  # fmt: skip
REPLICATION = _entry(
    "replication", "{figures}/REPLICATION.md", TextFile(), "compared",
    "the replication report, every finding with its number (the direct method's once run)",
)  # fmt: skip
ERRATUM = _entry(
    "erratum", "{figures}/ERRATUM.md", TextFile(), "compared",
    "every departure of the printed text, with the number that decides it",
)  # fmt: skip
REPLICATION_NUMBERS = _entry(
    "replication_numbers", "{results}/replication_numbers.json", Record({}), "compared",
    "every number the replication report states",
)  # fmt: skip

# -- the parameter study (target study) and the benchmarks ----------------------------------------

_STUDY = "{results}/study/k={k}/E0={case}"
STUDY_SOLUTION = _entry(
    "study_solution", f"{_STUDY}/solution.json", Record(_SOLUTION_KEYS), "study",
    "one case of the parameter study",
)  # fmt: skip
STUDY_TRAJECTORY = _entry(
    "study_trajectory", f"{_STUDY}/trajectory.csv", NumericTable(("t",) + REDUCED), "study",
    "its extremal",
)  # fmt: skip
STUDY_SUMMARY = _entry(
    "study_summary", "{results}/study/summary.csv",
    NumericTable(("k", "E0", "tf", "p1_final", "p2_final", "p3_final", "residual_norm",
                  "tf_halving_delta", "nfev"), rising=False),
    "study", "every solved case of the study, sorted by (k, E0)",
)  # fmt: skip

# -- the maps over the design parameters (target maps) --------------------------------------------

#: A map's columns: ``model``, its one or two varied parameters (the names of the run's
#: system's parameters: for the paper's, config keys), then what it
#: shows: the critical energy E0c (``t_star``: the time at which F_N vanishes there), or t_f
#: at chosen energies E0 (with the point's E0c, so that E0 > E0c marks where a one-sided track
#: detaches). ``success`` False: the point failed, NaN values, ``reason`` says why in one line.
MAP_LAYOUT = MapTable(
    lead=("model",),
    tails=(("E0c", "success", "reason", "t_star"), ("E0", "tf", "E0c", "success", "reason")),
    kinds=dict(model=TEXT, success=FLAG, reason=TEXT),
    nan=("E0c", "t_star", "tf"), empty=("reason",),
)  # fmt: skip
#: The quantities a map shows, each with its tail of :data:`MAP_LAYOUT`.
MAP_QUANTITIES = {"E0c": 0, "tf": 1}
MAP_CHUNK = _entry(
    "map_chunk", "{results}/maps/{map}/{model}/chunk_{chunk}.csv", MAP_LAYOUT, "maps",
    "one chunk of a map for one model, solved by continuation in one job",
)  # fmt: skip
MAP_TABLE = _entry(
    "map_table", "{results}/maps/{map}.csv", MAP_LAYOUT, "maps",
    "a map over one or two parameters: its chunks of every model, in grid order",
)  # fmt: skip
MAP_FIGURE = _entry(
    "map_figure", "{figures}/maps/{map}.{ext}", Figure(), "maps",
    "a map drawn: heat map with contours (two parameters) or curves (one)", exts=("pdf", "png"),
)  # fmt: skip
#: A curve's columns: ``model``, its parameter, then E0c, the time t* of the minimum of F_N
#: and t_f there, where the minimum lies (``case``: interior, start, end), dh/dE0 (``slope``,
#: h = min_t F_N |v_b|) and which critical energy it is (``root``: upper, or lower past a
#: turn), the ``event`` at the point (turn, jump, end, start) and its ``detail``. The last row
#: of each model says how its curve ended (event ``stop`` where it reached its end, ``failed``
#: where it could not go on): its detail the reason, its numbers NaN.
CURVE_LAYOUT = MapTable(
    lead=("model",),
    tails=(("E0c", "t_star", "tf", "case", "slope", "root", "event", "detail"),),
    kinds=dict(model=TEXT, case=TEXT, root=TEXT, event=TEXT, detail=TEXT),
    nan=("E0c", "t_star", "tf", "slope"), empty=("case", "root", "event", "detail"),
)  # fmt: skip
MAP_CURVE = _entry(
    "map_curve", "{results}/maps/curves/{curve}.csv", CURVE_LAYOUT, "maps",
    "the critical energy along one parameter, continued on the augmented system, per model",
)  # fmt: skip
MAP_CURVE_FIGURE = _entry(
    "map_curve_figure", "{figures}/maps/curves/{curve}.{ext}", Figure(), "maps",
    "a curve drawn: E0c and t*/t_f along the parameter, its events marked", exts=("pdf", "png"),
)  # fmt: skip

BENCHMARKS = _entry(
    "benchmarks", "results/benchmarks.csv",
    RowTable(("section", "item", "case", "runs", "median_s", "min_s", "max_s", "tf",
              "tf_minus_shooting", "ratio_to_shooting", "detail"),
             kinds=dict.fromkeys(("section", "item", "case", "runs", "median_s", "min_s", "max_s",
                                  "tf", "tf_minus_shooting", "ratio_to_shooting", "detail"), TEXT),
             empty=("case", "tf", "tf_minus_shooting", "ratio_to_shooting", "detail")),
    "benchmark", "the benchmarks' timings (benchmarks/), read by the README step",
)  # fmt: skip


# -- which kind a path is -------------------------------------------------------------------------

#: What each placeholder matches in a path on disk.
_MATCH = {
    "results": r"results(?:/runs/[^/]+)?",
    "figures": r"paper_figures(?:/runs/[^/]+)?",
    "tree": r"results(?:/runs/[^/]+)?(?:/variants/[^/]+)?",
    "figtree": r"paper_figures(?:/runs/[^/]+)?(?:/(?:" + "|".join(map(re.escape, MODELS)) + "))?",
    "case": r"[^/]+",
    "variant": r"[^/]+",
    "k": r"[^/]+",
    "map": r"[^/]+",
    "curve": r"[^/]+",
    "model": r"[^/]+",
    "chunk": r"[0-9]+",
    "ext": r"pdf|png",
}


def _regex(pattern: str) -> re.Pattern:
    parts = re.split(r"\{(\w+)\}", pattern)
    body = "".join(re.escape(p) if i % 2 == 0 else f"(?:{_MATCH[p]})" for i, p in enumerate(parts))
    return re.compile(rf"(?:.*/)?{body}")


_REGEXES = {name: _regex(entry.pattern) for name, entry in ENTRIES.items()}


def entry_of(path) -> Artifact | None:
    """The kind of the artifact at ``path`` (relative to the working directory, or under
    another folder), or ``None`` if it is none of the catalog's."""
    text = str(path).replace("\\", "/")
    for name, regex in _REGEXES.items():
        if regex.fullmatch(text):
            return ENTRIES[name]
    return None
