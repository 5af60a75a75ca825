"""The catalog of artifacts: every kind of file the pipeline makes, each written down once.

One :class:`Artifact` per kind holds its path pattern, its layout (:mod:`.layouts`: the
columns, or the JSON keys and their types, and where a value may be missing or unbounded) and
so its one checked reader (:meth:`Artifact.read`) and its one writer (:meth:`Artifact.write`),
and the scope in which a run makes it. Everything that names or reads an artifact takes it from
here: the rules (their inputs and outputs), the tasks, the manifest, the reports, ``make
verify`` and the tests. A module of data, hence longer than the others.

Path patterns. The placeholders are those of the workflow's wildcards: ``{results}`` and
``{figures}``, the two folders of a run (``results`` and ``paper_figures`` for the paper's run,
``results/runs/<run>`` and ``paper_figures/runs/<run>`` for another, see :class:`RunPlan`);
``{tree}``, the results of one model inside them (``{results}`` for the configured model,
``{results}/variants/<model>`` for the other); ``{figtree}``, the figures of one model's paper
(``{figures}``, and ``{figures}/<model>`` for the other); ``{case}``, the key of an energy case
(:mod:`.cases`); ``{ext}`` of a figure (``pdf``, ``png``); ``{variant}`` (a model, in the
direct method's paths) and ``{k}`` (a mass rate, in the parameter study's).

Scopes. Each artifact says in which of a run's sets it exists (:data:`SCOPES`), so that the
list of a run's artifacts, its rule ``all`` and its manifest, is computed from the catalog
(:func:`artifacts`), never gathered rule by rule.

To add a kind of artifact: one entry here, one rule naming it, one task writing it.
"""

from __future__ import annotations

import itertools
import re
import string
from dataclasses import dataclass, field

from . import integrity
from .cases import own_cases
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
from .map_grid import AXES
from .params import MODELS
from .solver_setting import RECORD_LAYOUT as _SOLVER_KEYS
from .state import REDUCED

#: The sets of a run in which an artifact exists, each with the wildcards it is expanded over
#: (:class:`RunPlan` says which cases each tree has): ``tree`` each model tree; ``figtree``
#: each model's figure folder (its paper: Table 1, Figures 2-6); ``solved``, ``analysed``,
#: ``realized`` each case of each tree solved, analysed for the figures, rolled on its
#: centrodes; ``run`` once per run; ``compared`` once per run with the paper's physics (the
#: diff against the printed Table 1 and the reports built on it); ``direct`` and ``study`` the
#: ``maps`` the targets of the same names; ``input`` and ``benchmark`` no run's.
SCOPES = ("tree", "figtree", "solved", "analysed", "realized", "run", "compared", "direct")
SCOPES += ("study", "maps", "input", "benchmark")
#: The scopes of a run's default target (rule ``all``) and of its manifest.
DEFAULT_SCOPES = ("tree", "figtree", "solved", "analysed", "realized", "run", "compared")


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
    NumericTable(("t", "x_C", "y_C", "x_A", "y_A", "x_B", "y_B", "x_b", "y_b", "xi_r", "eta_r",
                  "x_r0", "y_r0", "x_rf", "y_rf")),
    "analysed", "paths of C, A, B; fixed (42) and moving (43) centrodes",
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
    "run", "the paper's textual claims, checked",
)  # fmt: skip
_QUANTITIES = ("tf", "p1f", "p2f", "p3f")
VARIANTS = _entry(
    "variants", "{results}/variants.csv",
    RowTable(("case", "E0") + tuple(f"{q}_{s}" for q in _QUANTITIES for s in (*MODELS, "rel_diff")),
             kinds=dict(case=TEXT)),
    "run", "t_f and final velocities of both models per case",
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
    about="the printed model against the consistent one over E0", **_FIGURE,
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

#: A map's columns: ``model``, its one or two varied parameters (config keys), then what it
#: shows: the critical energy E0c (``t_star``: the time at which F_N vanishes there), or t_f
#: at chosen energies E0 (with the point's E0c, so that E0 > E0c marks where a one-sided track
#: detaches). ``success`` False: the point failed, NaN values, ``reason`` says why in one line.
MAP_LAYOUT = MapTable(
    lead=("model",),
    parameters=AXES,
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
    lead=("model",), parameters=AXES,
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


# -- a run's artifacts ----------------------------------------------------------------------------


@dataclass(frozen=True)
class RunPlan:
    """What one run makes: its folders, its model trees and the cases of each.

    ``trees`` maps each model tree to its model, the configured model's first; ``cases`` are
    the configured energy cases (Table 1 of the configured model, and the cases at which both
    models are compared), ``centrode_cases`` those of Figure 6; ``compare`` whether the run has
    the paper's physics (and so its diff against the printed Table 1). Each tree's paper (its
    Table 1 and Figures 2-6) is drawn into its figure folder (:attr:`figtrees`).
    """

    results: str
    figures: str
    trees: dict
    cases: tuple
    centrode_cases: tuple = ()
    compare: bool = True
    study_k: tuple = ()
    study_cases: tuple = ()
    direct_models: tuple = field(default=MODELS)
    #: Chunks of starts of the direct method's multistart, per model and case.
    direct_chunks: int = 0
    #: The cases of the printed model's bounded-control solves (``direct.bounded_control``).
    bounded_cases: tuple = ()
    #: The maps of the run: ``{name: (models, chunks)}``, each map solved for each of its
    #: models in ``chunks`` chunks.
    maps: dict = field(default_factory=dict)
    #: The curves of the run, by name.
    curves: tuple = ()

    @property
    def main(self) -> str:
        return next(iter(self.trees))

    @property
    def figtrees(self) -> dict:
        """Figure folder -> its model tree: the run's figures for the configured model, a
        folder of the other model's name inside it for the other's paper."""
        return {
            (self.figures if tree == self.main else f"{self.figures}/{model}"): tree
            for tree, model in self.trees.items()
        }

    def paper_cases(self, tree: str) -> list:
        """The cases of the tree's own paper: its Table 1 rows and the cases of Figures 2-5
        (row 7 at the tree's own model's critical energy)."""
        return list(self.cases) if tree == self.main else own_cases(self.cases)

    def analysed(self, tree: str) -> list:
        """The cases of the tree analysed for its figures (Figures 2-6)."""
        return list(dict.fromkeys(self.paper_cases(tree) + list(self.centrode_cases)))

    def realized(self, tree: str) -> list:
        """The cases of the tree rolled on their centrodes: the compared ones and its paper's."""
        return list(dict.fromkeys(list(self.cases) + self.paper_cases(tree)))

    def solved(self, tree: str) -> list:
        return list(dict.fromkeys(self.realized(tree) + self.analysed(tree)))

    def path(self, entry: Artifact, **wildcards) -> str:
        """``entry``'s pattern with the run's folders and the given wildcards filled in; the
        other placeholders stay (``{tree}``, ``{case}``: the wildcards of a rule)."""
        values = {"results": self.results, "figures": self.figures, **wildcards}
        return _fill(entry.pattern, values)

    def paths(self, entry: Artifact, **lists) -> list[str]:
        """:meth:`path` for every combination of the values in ``lists`` (in their order)."""
        names = list(lists)
        combos = itertools.product(*(lists[n] for n in names))
        return [self.path(entry, **dict(zip(names, c, strict=True))) for c in combos]

    def per_tree(self, entry: Artifact, cases_of) -> list[str]:
        """:meth:`path` of ``entry`` for every tree and each of the tree's ``cases_of(tree)``."""
        return [
            p for tree in self.trees for p in self.paths(entry, tree=[tree], case=cases_of(tree))
        ]

    def expand(self, entry: Artifact) -> list[str]:
        """Every path of ``entry`` in this run (by its scope); empty where it has none."""
        exts = {"ext": entry.exts} if entry.exts else {}
        by_scope = {
            "tree": lambda: self.paths(entry, tree=list(self.trees), **exts),
            "figtree": lambda: self.paths(entry, figtree=list(self.figtrees), **exts),
            "solved": lambda: self.per_tree(entry, self.solved),
            "analysed": lambda: self.per_tree(entry, self.analysed),
            "realized": lambda: self.per_tree(entry, self.realized),
            "run": lambda: self.paths(entry, **exts),
            "compared": lambda: self.paths(entry) if self.compare else [],
            "direct": lambda: self._direct(entry),
            "study": lambda: self._study(entry),
            "maps": lambda: self._maps(entry),
        }
        return by_scope[entry.scope]() if entry.scope in by_scope else []

    def _direct(self, entry):
        if "chunk" in entry.wildcards:
            return self.multistart_chunks()
        if "variant" in entry.wildcards:
            return self.paths(entry, variant=self.direct_models, case=self.cases)
        if "case" in entry.wildcards:
            return self.paths(entry, case=self.bounded_cases)
        if entry is DIRECT_BOUNDED and not self.bounded_cases:
            return []
        return self.paths(entry)

    def multistart_chunks(self, variants=None, cases=None) -> list[str]:
        """The chunks of the multistart (of ``variants`` and ``cases``, by default all), model
        by model, case by case, in chunk order."""
        return self.paths(
            DIRECT_MULTISTART_CHUNK,
            variant=self.direct_models if variants is None else variants,
            case=self.cases if cases is None else cases,
            chunk=range(self.direct_chunks),
        )

    def _study(self, entry):
        if "k" in entry.wildcards:
            return self.paths(entry, k=self.study_k, case=self.study_cases)
        return self.paths(entry)

    def map_chunks(self, name: str) -> list[str]:
        """The chunks of map ``name``, model by model, each in grid order."""
        models, chunks = self.maps[name]
        return [
            self.path(MAP_CHUNK, map=name, model=m, chunk=c) for m in models for c in range(chunks)
        ]

    def _maps(self, entry):
        exts = {"ext": entry.exts} if entry.exts else {}
        if "chunk" in entry.wildcards:
            return [p for name in self.maps for p in self.map_chunks(name)]
        if "curve" in entry.wildcards:
            return self.paths(entry, curve=list(self.curves), **exts)
        return self.paths(entry, map=list(self.maps), **exts)


def _fill(pattern: str, values: dict) -> str:
    """``pattern`` with the placeholders in ``values`` replaced, the others kept as they are."""
    return re.sub(r"\{(\w+)\}", lambda m: str(values.get(m.group(1), m.group(0))), pattern)


def artifacts(plan: RunPlan, scopes=DEFAULT_SCOPES) -> list[str]:
    """Every artifact of the run ``plan`` in ``scopes``, sorted, each once."""
    found = set()
    for entry in ENTRIES.values():
        if entry.scope in scopes:
            found.update(plan.expand(entry))
    return sorted(found)


# -- which kind a path is -------------------------------------------------------------------------

#: What each placeholder matches in a path on disk.
_MATCH = {
    "results": r"results(?:/runs/[^/]+)?",
    "figures": r"paper_figures(?:/runs/[^/]+)?",
    "tree": r"results(?:/runs/[^/]+)?(?:/variants/[^/]+)?",
    "figtree": r"paper_figures(?:/runs/[^/]+)?(?:/(?:as_printed|consistent))?",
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
