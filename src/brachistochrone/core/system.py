r"""A described system as the solver asks it: one variant of its equations at given values.

:class:`System` pairs a checked description (:mod:`.description`) with a variant of its
equations (the derived one, eqs. 3-17, named by the file's key ``derived``, default
``derived``; or one the file declares, ``as_printed``) and answers what
the solving layer needs, without sympy and without the equations themselves:

``physical``
    the parameter vector ``par`` of the generated code: the equation parameters
    (:meth:`~.description.SystemDescription.equation_parameters`) in declaration order;
    parameters used only by ``final`` stay out of it and enter the final position only, as
    the paper's ``a`` does;
``q_final``, ``a``
    the final position (eq. 13) and the length that scales its residual (below);
``initial_metric``, ``initial_potential``, ``initial_mass``, ``gravity``
    ``a_ij(q0, t0)`` of eq. (3), ``Pi(q0, t0)`` of eq. (5) (need not be 0), the total mass at
    ``t0`` and ``g``: the energy (12) at the start is ``1/2 p.a(q0, t0) p + Pi(q0, t0)``;
``mass_depletion_time``, ``depleted_point``
    the first time a point's mass law (eq. 1) reaches zero, and that point's name;
``problem_parameters``, ``final_gradient``, ``scale_gradient``
    the parameters the problem depends on, and the exact derivatives of the final position
    and of ``a`` with respect to them (the sensitivities' seeds).

The paper's disk
----------------
A description whose equations are those of the paper's disk, formula for formula (the body
``{M, M*R**2}``, the points ``A``, ``B`` at ``(-R, 0)``, ``(R, 0)`` with ``m0 - k*t`` and
``(-v_r, 0)``, ``(0, -v_r)``, gravity ``g``, no forces: ``config/systems/paper.yaml``), or
any description solved with the variant ``as_printed`` (which *is* eq. 18 of that disk), is
the problem of :class:`~.params.Params`; :attr:`System.paper` is that ``Params`` (model
the paper's derived variant, named in ``paper.yaml`` (``consistent``), for the derived variant,
and ``as_printed``), and every quantity above is read from it. So the paper's system keeps every
number of today's paths: the necessary conditions of :mod:`.feasibility` (proved for that
disk), ``m0/k``, the metric ``W diag(1, 1, R^2)``, the scale ``a``.

Any other system
----------------
The quantities are evaluated from the description (:func:`.expressions.evaluate`): the metric
of a rigid body carrying points at ``q = 0`` (``a_11 = a_22 = m``, ``a_12 = 0``,
``(a_13, a_23) = J S = (-S_eta, S_xi)`` with ``S = sum_l m_l s_l`` the first moment about
``C``, ``a_33 = I_C + sum_l m_l |s_l|^2``, as :mod:`brachistochrone.symbolic.system` derives
it), ``Pi(q0) = g sum_l m_l(0) eta_l`` (``y_l = eta_l`` at ``q = 0``), the residual scale
``a`` the chord of the centre's displacement (1 m where the centre returns to its start), and
the time each point's mass runs out by a scan of its law on :data:`DEPLETION_GRID` followed by
bisection (where the law turns negative).

A point of a map or a curve is the problem with some of its parameters set by name
(:func:`with_parameters`, over :func:`parameter_names`), the same variant.

The module is ~500 lines: each quantity the solver asks has its two answers, the paper's disk's
and any system's, side by side, so that they cannot drift apart.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .description import DERIVED, PRINTED, SystemDescription, load, with_values
from .expressions import TIME, DescriptionError, evaluate, first_line, gradient
from .params import PARAM_NAMES, ParameterError, Params, from_sections, not_allowed, one_of

#: The times [s] at which the mass laws are scanned for the first zero: 0, then 200 per
#: decade from 1e-6 s to 1e6 s (1.2 % apart; a law that dips below zero and back between
#: two of them is not seen). Past 1e6 s (11.6 days) no motion of a described system is sought.
DEPLETION_GRID = np.concatenate([[0.0], np.geomspace(1e-6, 1e6, 2401)])

#: Bisection of a zero of a mass law between two grid times, to the resolution of a double.
DEPLETION_BISECTIONS = 200


@functools.cache
def paper_description() -> SystemDescription:
    """The paper's system, ``config/systems/paper.yaml`` (:data:`.meanings.PAPER_FILE`): the
    one place its body, points, mass laws and thrusts are written."""
    from .meanings import PAPER_FILE

    return load(PAPER_FILE)


def _trees(expressions) -> tuple:
    return tuple(e.tree for e in expressions)


def is_paper_disk(desc: SystemDescription) -> bool:
    """Whether the equations of ``desc`` are the paper's disk formula for formula: those of
    :func:`paper_description` (the module docstring)."""
    paper = paper_description()
    if desc.equation_parameters() != PARAM_NAMES or len(desc.points) != len(paper.points):
        return False
    return _trees(e for _k, e in desc.equation_expressions()) == _trees(
        e for _k, e in paper.equation_expressions()
    )


def paper_params(desc: SystemDescription, model: str) -> Params:
    """The :class:`Params` of the paper's disk at the values of ``desc`` with model ``model``:
    the boundary keys of ``paper.yaml`` where the final position is written with them, else
    ``a = 1`` and the final position as it is."""
    values = desc.values()
    physical = {name: values[name] for name in PARAM_NAMES}
    keys = ("a", "q1_final_over_a", "q2_final", "q3_final_over_pi")
    if all(n in desc.parameters for n in keys) and (
        _trees(desc.final) == _trees(paper_description().final)
    ):
        boundary = {n: values[n] for n in keys}
    else:
        q1, q2, q3 = desc.final_values()
        boundary = {
            "a": 1.0,
            "q1_final_over_a": q1,
            "q2_final": q2,
            "q3_final_over_pi": q3 / math.pi,
        }
    return Params(model=model, **physical, **boundary)


# -- a described body at the start (eqs. 3, 5 at q = 0, t = 0) ----------------------------------


def _start_values(desc: SystemDescription) -> dict:
    return {**desc.values(), TIME: 0.0}


def start_masses(desc: SystemDescription) -> tuple:
    """The points' masses ``m_l(t0)`` [kg] (eq. 1)."""
    values = _start_values(desc)
    return tuple(evaluate(p.mass.tree, values) for p in desc.points)


def start_mass(desc: SystemDescription) -> float:
    """The total mass at ``t0`` [kg]: the body's and the points'."""
    return evaluate(desc.body.mass.tree, _start_values(desc)) + sum(start_masses(desc))


def start_mass_gradient(desc: SystemDescription, names) -> dict:
    """``d (total mass at t0) / d name`` for each of ``names``, exactly
    (:func:`.expressions.gradient` of the body's mass and each point's mass law at t0)."""
    values = _start_values(desc)
    trees = [desc.body.mass.tree, *(p.mass.tree for p in desc.points)]
    total = [0.0] * len(tuple(names))
    for tree in trees:
        total = [a + b for a, b in zip(total, gradient(tree, values, names), strict=True)]
    return dict(zip(names, total, strict=True))


def start_metric(desc: SystemDescription) -> tuple:
    """``a_ij(q0, t0)`` of eq. (3) of a rigid body carrying points, rows of three [kg, kg m,
    kg m^2] (the module docstring)."""
    values = _start_values(desc)
    total = start_mass(desc)
    rotational = evaluate(desc.body.inertia.tree, values)
    s_xi = s_eta = 0.0
    for point, m in zip(desc.points, start_masses(desc), strict=True):
        xi, eta = (evaluate(e.tree, values) for e in point.at)
        s_xi, s_eta = s_xi + m * xi, s_eta + m * eta
        rotational += m * (xi**2 + eta**2)
    a13, a23 = 0.0 - s_eta, s_xi  # 0.0 - : a body symmetric in eta has a13 = +0.0
    return ((total, 0.0, a13), (0.0, total, a23), (a13, a23, rotational))


def model_name(desc: SystemDescription, variant: str) -> str:
    """The name of the generated code of ``variant`` of ``desc`` (its ``MODEL``): for the
    derived equations the name the file gives them (key ``derived``; the paper's
    ``consistent``), or where it gives none the system's name (letters, digits and ``_.+-``
    kept, others ``_``) and ``-derived``; ``as_printed`` for eq. (18) as printed (the paper's
    model, whatever the file)."""
    if not desc.is_derived(variant):
        return variant
    return desc.derived if desc.derived != DERIVED else f"{safe_name(desc)}-{DERIVED}"


def safe_name(desc: SystemDescription) -> str:
    """The system's name with letters, digits and ``_.+-`` kept, any other character ``_``
    (for a file name or a string of generated code; a leading ``.`` too)."""
    safe = "".join(c if c.isalnum() or c in "_.+-" else "_" for c in desc.name)
    return "_" + safe[1:] if safe.startswith(".") else safe


@dataclass(frozen=True, eq=False)
class System:
    """A described system at given values, with the variant of its equations to solve (see
    the module docstring). Make one with :func:`system`."""

    description: SystemDescription
    variant: str | None = None  # the derived equations' (the file's key derived)

    def __post_init__(self):
        if self.variant is None:
            object.__setattr__(self, "variant", self.description.derived)
        if self.variant not in self.description.model_variants:
            raise ParameterError(
                [
                    not_allowed(
                        "model",
                        self.variant,
                        one_of(self.description.model_variants),
                        f"the variants of system {self.description.name}",
                    )
                ]
            )

    # -- what the generated code is and takes -------------------------------------------

    @property
    def name(self) -> str:
        return self.description.name

    @property
    def model(self) -> str:
        """The ``MODEL`` of the generated code this system is solved with."""
        return model_name(self.description, self.variant)

    @cached_property
    def physical(self) -> tuple:
        """The parameter vector ``par``: the equation parameters in declaration order."""
        values = self.description.values()
        return tuple(float(values[n]) for n in self.description.equation_parameters())

    @cached_property
    def paper(self) -> Params | None:
        """The :class:`Params` of the same problem where the system is the paper's disk (or
        solved as eq. 18 as printed), else ``None`` (module docstring)."""
        if self.variant == PRINTED:
            return paper_params(self.description, PRINTED)
        if is_paper_disk(self.description):
            return paper_params(self.description, paper_description().derived)
        return None

    # -- the boundary conditions (12)-(13) ----------------------------------------------

    @cached_property
    def q_final(self) -> tuple:
        if self.paper is not None:
            return self.paper.q_final
        return tuple(float(v) for v in self.description.final_values())

    @property
    def q2_final(self) -> float:
        return self.q_final[1]

    @cached_property
    def a(self) -> float:
        """The length [m] that scales the position residuals of the shooting (eq. 13)."""
        if self.paper is not None:
            return self.paper.a
        chord = math.hypot(self.q_final[0], self.q_final[1])
        return chord if chord > 0 else 1.0

    # -- what the solved problem depends on (the sensitivities' parameters) ------------

    @cached_property
    def problem_parameters(self) -> tuple:
        """The parameters the problem depends on: those of the equations and those of the
        final position (:meth:`~.description.SystemDescription.final_parameters`), in
        declaration order; a parameter that no formula uses is not one."""
        desc = self.description
        used = {*desc.equation_parameters(), *desc.final_parameters()}
        return tuple(name for name in desc.parameters if name in used)

    def final_gradient(self, names) -> np.ndarray:
        """``d q_final / d name`` for each of ``names``, shape ``(3, len(names))``: the
        description's ``final`` differentiated exactly (:func:`.expressions.gradient`), 0
        for a name it does not use. Any system but the paper's disk (whose final position is
        its :class:`Params`'s)."""
        self._generic("final_gradient")
        values = self.description.values()
        return np.array([gradient(e.tree, values, names) for e in self.description.final])

    def scale_gradient(self, names) -> np.ndarray:
        """``d a / d name`` for each of ``names``: the chord ``a = |(q1, q2)(t_f)|`` moves with
        the final position, ``(q1 dq1 + q2 dq2) / a``; 0 where ``a`` is the fixed 1 m."""
        self._generic("scale_gradient")
        q1, q2, _ = self.q_final
        chord = math.hypot(q1, q2)
        if chord == 0:
            return np.zeros(len(tuple(names)))
        dq = self.final_gradient(names)
        return (q1 * dq[0] + q2 * dq[1]) / chord

    def _generic(self, what: str) -> None:
        if self.paper is not None:
            raise ValueError(
                f"{what} of system {self.name}: it is the paper's disk, whose final position "
                "and scale a are those of its Params"
            )

    # -- the start: metric, potential, masses -------------------------------------------

    def _at_start(self) -> dict:
        return _start_values(self.description)

    @cached_property
    def _masses(self) -> tuple:
        return start_masses(self.description)

    @cached_property
    def initial_mass(self) -> float:
        """The total mass at ``t0`` [kg]."""
        if self.paper is not None:
            return self.paper.initial_mass
        return start_mass(self.description)

    @cached_property
    def gravity(self) -> float:
        if self.paper is not None:
            return self.paper.gravity
        return evaluate(self.description.gravity.tree, self._at_start())

    @cached_property
    def initial_metric(self) -> tuple:
        """``a_ij(q0, t0)`` of eq. (3), rows of three [kg, kg m, kg m^2]."""
        if self.paper is not None:
            return self.paper.initial_metric
        return start_metric(self.description)

    @cached_property
    def initial_potential(self) -> float:
        """``Pi(q0, t0)`` of eq. (5) [J]: ``g sum_l m_l(0) eta_l``."""
        if self.paper is not None:
            return self.paper.initial_potential
        values = self._at_start()
        heights = (evaluate(p.at[1].tree, values) for p in self.description.points)
        return self.gravity * sum(m * h for m, h in zip(self._masses, heights, strict=True))

    # -- the mass laws (eq. 1) ----------------------------------------------------------

    @cached_property
    def _depletion(self) -> tuple[float, str | None]:
        if self.paper is not None:
            return self.paper.mass_depletion_time, None
        found = (math.inf, None)
        for point in self.description.points:
            tau = depletion_time(point.mass.tree, self.description.values())
            if tau < found[0]:
                found = (tau, point.name)
        return found

    @property
    def mass_depletion_time(self) -> float:
        """The first time [s] a point's mass reaches zero (inf if none does)."""
        return self._depletion[0]

    @property
    def depleted_point(self) -> str | None:
        """The name of the point whose mass runs out first (``None`` for the paper's disk,
        whose points run out together, or where none does)."""
        return self._depletion[1]

    def as_record(self) -> dict:
        """``{name, sha256, parameters}``: the system and its effective values."""
        return {
            "name": self.name,
            "sha256": self.description.sha256,
            "parameters": self.description.values(),
        }

    def as_dict(self) -> dict:
        """The ``params`` of a record: every parameter's value by name and the variant as
        ``model`` (as :meth:`.params.Params.as_dict` for the paper's disk)."""
        return {**self.description.values(), "model": self.variant}

    def points(self) -> tuple:
        """``(name, xi, eta)`` of each point in the body frame [m], at the values."""
        return body_points(self.description)


def body_points(desc: SystemDescription) -> tuple:
    """``(name, xi, eta)`` of each point of ``desc`` in the body frame [m], at its values."""
    values = {**desc.values(), TIME: 0.0}
    return tuple((p.name, *(float(evaluate(e.tree, values)) for e in p.at)) for p in desc.points)


def sensitivity_parameters(problem: System | Params) -> tuple:
    """The parameters ``theta`` of the sensitivities of ``problem`` besides ``E0``
    (:mod:`brachistochrone.solving.sensitivity`): the paper's six and ``a`` for the paper's
    disk (a :class:`Params`, or a system that is it), else the system's
    :attr:`~System.problem_parameters` by their names."""
    if isinstance(problem, Params) or problem.paper is not None:
        return (*PARAM_NAMES, "a")
    return problem.problem_parameters


def parameter_names(problem: System | Params) -> tuple:
    """The names a map or a curve may vary in ``problem``
    (:mod:`brachistochrone.solving.maps`): every field of :class:`Params` but the model
    (the paper's disk as ``Params``), else every parameter of the system's description, in
    its order (for ``config/systems/paper.yaml`` the same ten names)."""
    if isinstance(problem, Params):
        return tuple(f.name for f in dataclasses.fields(Params) if f.name != "model")
    return tuple(problem.description.parameters)


def parameter_values(problem: System | Params) -> dict:
    """``name -> value`` of the :func:`parameter_names` of ``problem``, in their order."""
    values = problem.as_dict()
    return {name: values[name] for name in parameter_names(problem)}


def with_parameters(problem: System | Params, values: dict) -> System | Params:
    """``problem`` with the parameters ``values`` (name -> number) set, the same variant: a
    point of a map or a curve. :class:`Params` replaced field by field; a system's
    description set and checked again (:func:`.description.with_values`).

    Raises
    ------
    ParameterError
        A name that is not one of :func:`parameter_names` or a value that is not allowed
        (one line naming it), as :class:`Params` refuses one.
    """
    if isinstance(problem, Params):
        return dataclasses.replace(problem, **values)
    try:
        desc = with_values(problem.description, values)
    except DescriptionError as exc:
        raise ParameterError([first_line(exc)]) from None
    return System(desc, problem.variant)


def variant_of(problem: System | Params) -> str:
    """The variant ``problem`` is solved as: the model of :class:`Params` (``as_printed``,
    ``consistent``), a system's variant (``derived``, or one its file declares): the name a
    map's rows and the configuration's ``models`` give it."""
    return problem.model if isinstance(problem, Params) else problem.variant


def job_problem(model, physical=None, boundary=None, system=None, values=None):
    """The problem of a workflow job: the paper's :class:`Params` of the run's ``model``,
    ``physical`` (params) and ``boundary``, or, where the job names a ``system`` description
    (a run of a system of the user's), that system with ``values`` set, solved as the variant
    ``model``."""
    if not system:
        return from_sections(model, physical, boundary)
    return System(with_values(load(system), values or {}), model)


def problem_of(record: dict, path) -> System | Params:
    """The problem a record of a solve was made for: the described system at ``path`` (a
    run of a system of the user's) with the record's values and variant (the record's
    ``system``, whose SHA-256 must be the file's), else (no ``path``: the paper's run) the
    paper's :class:`Params` of its ``params``.

    Raises
    ------
    ValueError
        The file is not the description the record was made from.
    """
    if not path:
        return Params(**record["params"])
    desc = load(path)
    if desc.sha256 != record["system"]["sha256"]:
        raise ValueError(
            f"{path}: is not the description the record was made from (its SHA-256 "
            f"{desc.sha256[:12]}..., the record's {record['system']['sha256'][:12]}...)"
        )
    return System(with_values(desc, record["system"]["parameters"]), record["params"]["model"])


def problem_record(problem: System | Params, named: dict | None = None) -> dict:
    """The keys of a record that name its problem: ``params`` (values by name and the
    model) and ``system``, the system it is of (:meth:`System.as_record`; for the paper's
    disk ``named``, the record of ``paper.yaml`` at the run's values, where the job has it)."""
    if isinstance(problem, System):
        return {"params": problem.as_dict(), "system": problem.as_record()}
    return {"params": problem.as_dict(), **({"system": named} if named else {})}


def depletion_time(tree: tuple, values: dict) -> float:
    """The first ``t > 0`` [s] where the mass law ``tree`` crosses zero (where it turns
    negative: a law that underflows to 0, as ``exp(-t/tau)`` past ~745 tau, is not spent; one
    without a value there is), ``inf`` if it does not on :data:`DEPLETION_GRID`."""

    def spent(t: float) -> bool:
        m = evaluate(tree, {**values, TIME: t})
        return math.isnan(m) or m < 0

    previous = 0.0
    for t in DEPLETION_GRID[1:]:
        if spent(float(t)):
            if previous == 0.0 and not evaluate(tree, {**values, TIME: 0.0}) > 0:
                return 0.0  # empty at the start and spent at once
            lo, hi = previous, float(t)
            for _ in range(DEPLETION_BISECTIONS):
                mid = 0.5 * (lo + hi)
                if mid in (lo, hi):
                    break
                lo, hi = (lo, mid) if spent(mid) else (mid, hi)
            return hi
        previous = float(t)
    return math.inf


def system(path_or_desc, values: dict | None = None, variant: str | None = None) -> System:
    """The :class:`System` of a description file (or a loaded description), with the
    parameters ``values`` (name -> number) set and checked again, solved as ``variant``
    (default: its derived equations).

    Raises
    ------
    DescriptionError
        A file, a name or a value that is not allowed (one line).
    ParameterError
        A variant the file does not declare.
    """
    desc = path_or_desc if isinstance(path_or_desc, SystemDescription) else load(path_or_desc)
    if values:
        desc = with_values(desc, values)
    return System(desc, variant)
