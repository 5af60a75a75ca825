r"""Realization by centrodes: roll the system's real body on its own computed centrodes.

The paper's claim (its title and Section 2, eqs. 42-44): build the fixed centrode as a track
and the moving centrode as the body's profile; the body then rolls without slipping, driven
only by gravity and the thrust of the expelled particles, the track's reaction playing the
part of the controls, and follows the brachistochrone. This module computes what the real body
does on those curves (:func:`realize`): the body of the system's description (its mass, its
inertia about C, its centre of mass, its thrusts, gravity and forces), whose rolling terms are
generated from it (:mod:`.body_rolling`); for the paper's two models (``as_printed`` and
``consistent``) the body of ``config/systems/paper.yaml``. In four steps:

1. roll it (:func:`.extremal_rolling.roll_extremal`: the curves of eqs. 42-43 labelled by the
   extremal's time ``sigma``, the described body, from ``sigma = 0`` with ``sigma_dot = 1``);
2. check the curves themselves (:func:`.pose_check.check_pose`): the pose rebuilt from the
   two curves alone against the extremal's ``(q1, q2, q3)(sigma)``, the no-slip condition
   (equal speeds and arc lengths), eq. (44)'s normal reaction on the extremal;
3. sample the rolled motion (:func:`rolled_table`) with the extremal's reactions at the same
   ``sigma``;
4. compare (:func:`compare`): the time law ``sigma(t)`` against ``t``, the rolled reaction
   against the extremal's controls, and the energy and moment balances of the rolling.

For the derived equations of the body's own description (the model ``consistent`` for the
paper's) ``sigma(t) = t`` solves the 1-DOF equation exactly (its controls have zero power and
are the generalized reaction of Lagrange's equations), so the body arrives at ``t_f`` and the
rolled reaction is the extremal's ``(u1, u2)``. For ``as_printed`` the printed controls do work
``(1 - R^2)(u1 p1 + u2 p2)`` in the real mechanics, so the rolled motion differs; its outcome
is the finding.

The module is ~300 lines: the four steps, the records they fill and the body they roll, one
chain from a solved case to its row of ``realization.csv``.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from ..core.catalog import REALIZATION, ROLLED_MOTION
from ..numeric.rolling_body import CompiledBody
from ..postprocess.kinematics import friction_coefficient
from .body_rolling import DescribedBody
from .extremal_rolling import roll_extremal
from .pose_check import PoseCheck, check_pose, extremal_reactions
from .rolled_motion import (
    REALIZATION_CONTACT_TOL,
    REALIZATION_TABLE_POINTS,
    RolledMotion,
    merged,
)

#: Columns of the per-case table of the rolled motion, and of ``results/realization.csv`` (one
#: row per model and case), from the catalog.
TABLE_COLUMNS = ROLLED_MOTION.columns
ROW_COLUMNS = REALIZATION.columns


@dataclass(frozen=True)
class Deviations:
    """The rolled motion against the extremal at the same ``sigma``, and its balances
    (:func:`compare`).

    Attributes
    ----------
    max_time_law_deviation : float
        ``max |sigma(t) - t|`` [s]: zero if the body follows the extremal's time law.
    max_reaction_deviation, reaction_scale : float
        The rolled reaction of the track against the extremal's ``(u1, u2)``, and
        ``max |u|`` [N].
    max_F_N_deviation : float
        The rolled ``F_N`` against eq. (44)'s on the extremal [N].
    mu_max_attached : float
        The friction coefficient the rolling needs while a one-sided track holds it (nan if
        it detaches at once).
    energy_balance_residual : float
        ``max |E(t) - E(0) - w(t)|`` relative to ``max(max |E|, E0)``.
    moment_residual : float
        The moment balance about C with the reaction at the contact [N m].
    """

    max_time_law_deviation: float
    max_reaction_deviation: float
    reaction_scale: float
    max_F_N_deviation: float
    mu_max_attached: float
    energy_balance_residual: float
    moment_residual: float


@dataclass
class Realization:
    """Rolled motion of one case on its own centrodes (see :func:`realize`).

    Attributes
    ----------
    success : bool
        The rolling was computed (whatever its physical outcome).
    message : str
        The outcome in words, or why it failed.
    model, case : str
        The model variant and the case key (``"10"``, ..., ``"critical"``).
    E0, tf : float
        The case's initial energy [J] and minimum time [s].
    motion : RolledMotion
        The rolled motion itself (outcome, arrival, detachment, dense output).
    pose : PoseCheck or None
        The curves checked (None if the rolling failed).
    deviations : Deviations or None
        The rolled motion against the extremal (None if the rolling failed).
    table : dict
        Column (:data:`TABLE_COLUMNS`) -> array, per rolled sample, ascending in t.
    timings : dict
        Wall-clock seconds of the steps (``roll_s``, ``postprocess_s``, ``total_s``); kept out
        of :meth:`record`.
    """

    success: bool
    message: str
    model: str
    case: str
    E0: float
    tf: float
    motion: RolledMotion = field(repr=False)
    pose: PoseCheck | None = None
    deviations: Deviations | None = None
    table: dict = field(repr=False, default_factory=dict)
    timings: dict = field(default_factory=dict)

    @property
    def outcome(self) -> str:
        """``"arrived"``, ``"stalled"`` or ``"detached"``: what a one-sided track gives."""
        return self.motion.outcome

    @property
    def t_rolled(self) -> float:
        """Arrival time on a two-sided track [s]; nan if the body does not arrive."""
        return self.motion.t_end if self.motion.arrived else math.nan

    @property
    def rolled_minus_tf(self) -> float:
        return self.t_rolled - self.tf

    @property
    def detaches(self) -> bool:
        """Whether a one-sided track lets the body go before the end."""
        return not math.isnan(self.motion.t_detach)

    def record(self) -> dict:
        """The scalars of ``realization.json``: identity, outcome, :class:`PoseCheck`,
        :class:`Deviations` and the rolled extremes (no timings; nan where a time never
        comes)."""
        m = self.motion
        out = {
            "model": self.model,
            "case": self.case,
            "E0": self.E0,
            "tf": self.tf,
            "outcome": self.outcome,
            "message": self.message,
            "t_rolled": self.t_rolled,
            "rolled_minus_tf": self.rolled_minus_tf,
            "detaches": self.detaches,
        }
        if not self.success:
            return out
        out.update(asdict(self.pose), arc_length_slip_m=self.pose.arc_length_slip_m)
        out.update(asdict(self.deviations))
        out.update(
            min_F_N_rolled=m.min_F_N,
            t_min_F_N_rolled=m.t_min_F_N,
            sigma_min_F_N_rolled=m.sigma(m.t_min_F_N),
            t_detach=m.t_detach,
            sigma_detach=m.sigma_detach,
            arrived_two_sided=m.arrived,
            t_end=m.t_end,
            sigma_end=m.sigma_end,
            touches_zero=bool(abs(m.min_F_N) <= REALIZATION_CONTACT_TOL),
            nfev=m.nfev,
            samples=int(self.table["t"].size),
        )
        return out


def realize(
    result, compiled, params, case: str, body: CompiledBody, backend: str = "auto"
) -> Realization:
    """Roll the system's real body on the centrodes of one solved case.

    Parameters
    ----------
    result : ShootingResult
        A converged extremal with its dense interpolant ``result.sol``
        (:func:`brachistochrone.solving.extremal.solve_tpbvp` or
        :func:`brachistochrone.solving.extremal.reconstruct`).
    compiled : CompiledModel
        Generated code of the case's model (``compiled.name == params.model``).
    params : Params or System
        Parameters of the case (eq. 40) and its model variant, or a described system.
    case : str
        Case key (``"10"``, ..., ``"critical"``).
    body : CompiledBody
        The generated rolling of the real body: of the system's description
        (:func:`brachistochrone.symbolic.rolling_code.compile_body`), of ``paper.yaml`` for the
        paper's models.
    backend : {"auto", "native", "scipy"}
        How the rolling is integrated (:mod:`.extremal_rolling`); ``"auto"``: native where a C
        compiler works or the library is cached, else scipy.

    Returns
    -------
    Realization
        The rolled motion, the checks of the curves and the comparisons (the steps of the
        module docstring); ``success`` and ``message`` as a solver result.
    """
    start = time.perf_counter()
    if compiled.name != params.model:
        raise ValueError(f"model: params ask for {params.model!r}, code is {compiled.name!r}")
    described = described_body(body, params)
    motion = roll_extremal(result, compiled, params, described, backend)
    rolled = time.perf_counter()
    identity = dict(model=params.model, case=case, E0=float(result.E0), tf=float(result.tf))
    if not motion.success:
        return Realization(False, motion.message, motion=motion, **identity)
    pose_check = check_pose(motion.curves, motion.branch, result, compiled, params)
    samples, table = rolled_table(motion, compiled, params)
    deviations = compare(samples, table, motion, float(result.E0))
    end = time.perf_counter()
    timings = {"roll_s": rolled - start, "postprocess_s": end - rolled, "total_s": end - start}
    return Realization(
        True, motion.message, motion=motion, pose=pose_check, deviations=deviations,
        table=table, timings=timings, **identity,
    )  # fmt: skip


def described_body(body: CompiledBody, params) -> DescribedBody:
    """``body`` at the values of ``params``: a described system's own (its ``physical``, the
    equation parameters in the order its body was generated with), or those of a
    :class:`~brachistochrone.core.params.Params` by name (the paper's body)."""
    description = getattr(params, "description", None)
    if description is not None:
        values = description.values()
        par = tuple(float(values[name]) for name in body.parameters)
    else:
        missing = [name for name in body.parameters if not hasattr(params, name)]
        if missing:
            raise ValueError(
                f"body: {body.name!r} takes the parameters {', '.join(body.parameters)}; "
                f"the case's parameters have no {', '.join(missing)}"
            )
        par = tuple(float(getattr(params, name)) for name in body.parameters)
    return DescribedBody(body, par, float(params.mass_depletion_time))


def table_columns(body) -> tuple:
    """The columns of the per-case table of the rolled motion of ``body`` (a
    :class:`DescribedBody`): :data:`TABLE_COLUMNS` with the description's points in the place
    of the paper's ``x_A, y_A, x_B, y_B`` (the same for the paper's body)."""
    head, tail = TABLE_COLUMNS[: TABLE_COLUMNS.index("x_A")], TABLE_COLUMNS[-2:]
    points = tuple(f"{c}_{name}" for name in body.code.point_names for c in ("x", "y"))
    return head + points + tail


def rolled_table(motion: RolledMotion, compiled, params) -> tuple[dict, dict]:
    """The rolled motion sampled uniformly in t, with its sharp minima inserted.

    Returns ``(samples, table)``: every quantity of :meth:`RolledMotion.evaluate` (and the
    extremal's control ``u_extremal`` at the contact, from the extremal's state there,
    :meth:`RolledMotion.source`) on the grid, and the :func:`table_columns` of
    ``realization.csv`` (the description's points at the rolled poses).
    """
    t = np.linspace(0.0, motion.t_end, REALIZATION_TABLE_POINTS)
    m = motion.evaluate(merged(t, motion.sharp))
    extremal = extremal_reactions(motion.source(m["t"]), compiled, params)
    F_T_ext, F_N_ext, m["u_extremal"] = extremal
    points = motion.body.points(m["C"], m["phi"])
    F_T, F_N = np.asarray(m["F_T"]), np.asarray(m["F_N"])
    columns = (m["t"], m["sigma"], *m["C"], m["phi"], np.hypot(*m["v_C"]), F_T, F_N)
    columns += (friction_coefficient(F_T, F_N),)
    columns += tuple(v for name in motion.body.code.point_names for v in points[name])
    columns += (F_T_ext, F_N_ext)
    return m, dict(zip(table_columns(motion.body), columns, strict=True))


def compare(samples: dict, table: dict, motion: RolledMotion, E0: float) -> Deviations:
    """The rolled ``samples`` against the extremal (the ``table``'s extremal columns and the
    control ``u_extremal``), and the balances of the rolling."""
    t, sigma, u_ext = samples["t"], samples["sigma"], samples["u_extremal"]
    reaction = samples["reaction"]
    attached = t < motion.t_detach if motion.outcome == "detached" else np.ones(t.size, bool)
    mu = table["mu"]
    energy = np.asarray(samples["energy"])
    scale = max(float(np.max(np.abs(energy))), abs(E0))
    return Deviations(
        max_time_law_deviation=float(np.max(np.abs(sigma - t))),
        max_reaction_deviation=float(
            np.max(np.hypot(reaction[0] - u_ext[0], reaction[1] - u_ext[1]))
        ),
        reaction_scale=float(np.max(np.hypot(*u_ext))),
        max_F_N_deviation=float(np.max(np.abs(table["F_N"] - table["F_N_extremal"]))),
        mu_max_attached=float(np.max(mu[attached])) if attached.any() else math.nan,
        energy_balance_residual=float(np.max(np.abs(energy - energy[0] - samples["work"])) / scale),
        moment_residual=float(np.max(np.abs(samples["moment_residual"]))),
    )


def row(record: dict) -> dict:
    """The :data:`ROW_COLUMNS` of ``results/realization.csv`` from a :meth:`Realization.record`."""
    return {name: record.get(name, math.nan) for name in ROW_COLUMNS}
