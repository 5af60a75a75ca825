"""The paper's statements about Table 1 and Figures 2-6, checked against the computed cases.

Each check takes the per-case summaries written by rule ``analysis`` (sorted here by ``E0``)
and returns a :class:`Claim`: the statement, where the paper makes it, the numbers that decide
it, its verdict (:mod:`brachistochrone.core.verdicts`: ``holds``, ``fails``, or
``not evaluated`` when the configured cases cannot decide it), and over which range of ``E0``
it holds where it holds only in part.

One check per claim of the text, each short and read beside the paper; hence, thirteen of them,
longer than the house's ~300 lines.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import tolerances as tol
from ..core.trends import ranges_where
from ..core.verdicts import NOT_EVALUATED, verdict

#: ``min_t F_N`` counts as zero when below this fraction of the case's largest ``F_N``. The
#: critical energy is located to 1e-9 J and ``d(min F_N)/dE0`` is ~ -30 N/J there, and the
#: critical case is re-solved and re-integrated, which moves ``min F_N`` by ~1e-6 N (~1e-9 of
#: the ~770 N scale); 1e-6 of the scale (< 1 mN) keeps a wide margin and stays five orders
#: below the next case of Table 1 (64 N at 201 J).
ZERO_REACTION_REL_TOL = 1e-6

#: "Grows without bound" needs ``|F_T|`` to stay away from zero where ``F_N -> 0``, so that
#: ``|F_T| / F_N`` diverges like ``1 / F_N``: at least this fraction of the case's largest F_N.
TANGENTIAL_FRACTION = 0.1

#: Normalised times ``s = t / t_f`` on which the curves F_N of neighbouring energies are
#: compared (1e-3 of the motion apart: finer than any feature but the near-cusp).
COMPARISON_POINTS = 1001


@dataclass(frozen=True)
class Claim:
    claim: str
    paper: str
    evidence: str
    verdict: str
    where: str = ""

    def row(self) -> tuple:
        return (self.claim, self.paper, self.evidence, self.verdict, self.where)


def _e(value: float) -> str:
    return f"{value:.6g}"


def _series(summaries, values) -> str:
    return "; ".join(f"{_e(s['E0'])} J: {_e(v)}" for s, v in zip(summaries, values, strict=True))


def _ordered(summaries):
    return sorted(summaries, key=lambda s: s["E0"])


def _where(ranges) -> str:
    return "; ".join(f"E0 from {_e(a)} to {_e(b)} J" for a, b in ranges) or "nowhere"


def monotone(summaries, key: str, decreasing: bool, claim: str, paper: str, label: str) -> Claim:
    """Claim that ``key`` of the summaries falls (or rises) strictly as E0 rises."""
    s = _ordered(summaries)
    if len(s) < 2:
        return Claim(claim, paper, "needs at least two energies", NOT_EVALUATED)
    E = [r["E0"] for r in s]
    v = [key(r) for r in s]
    runs = ranges_where(E, v, -1 if decreasing else 1)
    holds = len(runs) == 1 and runs[0] == (E[0], E[-1])
    where = _where(runs) if holds else f"only for {_where(runs)}"
    return Claim(claim, paper, f"{label}: {_series(s, v)}", verdict(holds), where)


def rises_then_falls(summaries, key, claim: str, paper: str, label: str) -> Claim:
    """Claim that ``key`` rises strictly to an interior maximum, then falls strictly."""
    s = _ordered(summaries)
    if len(s) < 3:
        return Claim(claim, paper, "needs at least three energies", NOT_EVALUATED)
    E = [r["E0"] for r in s]
    v = np.array([key(r) for r in s])
    k = int(np.argmax(v))
    up, down = np.diff(v[: k + 1]), np.diff(v[k:])
    holds = 0 < k < len(v) - 1 and bool(np.all(up > 0) and np.all(down < 0))
    evidence = f"{label}: {_series(s, v)}; largest at {_e(E[k])} J"
    return Claim(claim, paper, evidence, verdict(holds), f"peak at E0 = {_e(E[k])} J")


def kelley_everywhere(summaries) -> Claim:
    s = _ordered(summaries)
    ok = all(r["kelley"]["positive_definite"] for r in s)
    worst = min(s, key=lambda r: r["kelley"]["eig_min"])
    evidence = (
        f"smallest eigenvalue of K over all samples of all cases: "
        f"{_e(worst['kelley']['eig_min'])} N^-2 s^-2 (E0 = {_e(worst['E0'])} J, "
        f"t = {_e(worst['kelley']['t_eig_min'])} s); per case: "
        + _series(s, [r["kelley"]["eig_min"] for r in s])
    )
    return Claim(
        "Kelley's condition holds for every case (K positive definite)",
        "Fig. 5, eq. (39)",
        evidence,
        verdict(ok),
        "all cases" if ok else "",
    )


def reaction_zero_at_critical(summaries) -> Claim:
    claim = "min F_N reaches zero at the critical energy and is positive below it"
    paper = "Fig. 3 text, Table 1 row 7"
    s = _ordered(summaries)
    critical = [r for r in s if r["case"] == "critical"]
    if not critical:
        return Claim(claim, paper, "no 'critical' case among the energies", NOT_EVALUATED)
    c = critical[0]
    zero = abs(c["F_N_min"]) <= ZERO_REACTION_REL_TOL * c["F_N_max"]
    below = [r for r in s if r["E0"] < c["E0"]]
    positive = all(r["F_N_min"] > 0 for r in below)
    evidence = (
        f"at E0c = {c['E0']!r} J: min F_N = {c['F_N_min']:.3g} N at t = {_e(c['t_F_N_min'])} s "
        f"(zero within {ZERO_REACTION_REL_TOL:g} x max F_N = {c['F_N_max']:.4g} N); below E0c: "
        + _series(below, [r["F_N_min"] for r in below])
    )
    return Claim(claim, paper, evidence, verdict(zero and positive))


def _pointwise_fractions(s, curves) -> list[float]:
    """For each neighbouring pair of energies: fraction of normalised time where F_N falls."""
    grid = np.linspace(0.0, 1.0, COMPARISON_POINTS)
    sampled = [np.interp(grid, d["t"] / r["tf"], d["F_N"]) for r, d in zip(s, curves, strict=True)]
    return [float(np.mean(b < a)) for a, b in zip(sampled[:-1], sampled[1:], strict=True)]


def reaction_decreases(summaries, curves) -> list[Claim]:
    """The normal reaction decreases as E0 rises, judged three ways.

    ``curves`` are the reaction tables (dicts with ``t`` and ``F_N``) in the order of
    ``summaries``.
    """
    claim = "the normal reaction of the fixed centrode decreases as E0 rises"
    paper = "Fig. 3 text; Conclusions"
    order = sorted(range(len(summaries)), key=lambda i: summaries[i]["E0"])
    s = [summaries[i] for i in order]
    out = [
        monotone(s, lambda r: r["F_N_min"], True, claim + " (min over t)", paper, "min_t F_N [N]"),
        monotone(
            s, lambda r: r["F_N_mean"], True, claim + " (time average)", paper, "mean F_N [N]"
        ),
    ]
    if len(s) < 2:
        return out
    fractions = _pointwise_fractions(s, [curves[i] for i in order])
    pairs = [f"{_e(a['E0'])}->{_e(b['E0'])} J" for a, b in zip(s[:-1], s[1:], strict=True)]
    evidence = "fraction of t/t_f in [0, 1] where F_N is lower at the higher energy: " + "; ".join(
        f"{p}: {f:.3f}" for p, f in zip(pairs, fractions, strict=True)
    )
    whole = [p for p, f in zip(pairs, fractions, strict=True) if f == 1.0]
    out.append(
        Claim(
            claim + " (at every t/t_f)",
            paper,
            evidence,
            verdict(len(whole) == len(pairs)),
            "pairs where it holds at every t/t_f: " + ("; ".join(whole) or "none"),
        )
    )
    return out


def friction_unbounded(summaries) -> list[Claim]:
    """|F_T| / F_N grows without bound as F_N -> 0; and is larger where F_N is smaller."""
    s = _ordered(summaries)
    low = min(s, key=lambda r: r["F_N_min"])
    reaches_zero = abs(low["F_N_min"]) <= ZERO_REACTION_REL_TOL * low["F_N_max"]
    tangential = abs(low["F_T_at_F_N_min"]) >= TANGENTIAL_FRACTION * low["F_N_max"]
    mu = low["mu_at_F_N_min"]
    evidence = (
        f"lowest normal reaction: min F_N = {low['F_N_min']:.3g} N at E0 = {_e(low['E0'])} J, "
        f"t = {_e(low['t_F_N_min'])} s, where |F_T| = {abs(low['F_T_at_F_N_min']):.4g} N, so "
        f"|F_T|/F_N = {'unbounded (F_N <= 0)' if mu is None else _e(mu)}; per case "
        "(min F_N [N], |F_T|/F_N there): "
        + "; ".join(
            f"{_e(r['E0'])} J: ({_e(r['F_N_min'])}, "
            f"{'inf' if r['mu_at_F_N_min'] is None else _e(r['mu_at_F_N_min'])})"
            for r in s
        )
    )
    if not reaches_zero:
        decided, where = NOT_EVALUATED, "no case has min F_N = 0 (add the critical case)"
    else:
        decided = verdict(tangential)
        where = f"at E0 = {_e(low['E0'])} J, t = {_e(low['t_F_N_min'])} s" if tangential else ""
    first = Claim(
        "the friction coefficient |F_T|/F_N tends to infinity as F_N -> 0",
        "Fig. 4 text",
        evidence,
        decided,
        where,
    )
    by_reaction = sorted(s, key=lambda r: r["F_N_min"])
    peaks = [np.inf if r["mu_max"] is None else r["mu_max"] for r in by_reaction]
    ordered = all(a > b for a, b in zip(peaks[:-1], peaks[1:], strict=True))
    second = Claim(
        "the friction coefficient increases as the normal reaction decreases (across cases)",
        "Fig. 4 text",
        "cases by rising min F_N [N] with their max |F_T|/F_N: "
        + "; ".join(
            f"{_e(r['E0'])} J: ({_e(r['F_N_min'])}, {_e(p)})"
            for r, p in zip(by_reaction, peaks, strict=True)
        ),
        verdict(ordered),
        "max |F_T|/F_N falls monotonically with rising min F_N" if ordered else "",
    )
    return [first, second]


def realized_by_centrodes(realizations) -> list[Claim]:
    """The title claim, per model: the disk rolled on its own centrodes follows the extremal.

    ``realizations`` are the per-case summaries of rule ``realization`` (both models). A model's
    extremals are realized when in every case the rolled body arrives within
    ``REALIZATION_TIME_TOL`` of t_f and the pose rebuilt from the centrodes is within
    ``REALIZATION_POSE_TOL`` of the extremal's; where the rolled normal reaction changes sign
    the one-sided track of the paper loses the body (it needs toothed centrodes there).
    """
    claims = []
    for model in dict.fromkeys(r["model"] for r in realizations):
        rows = sorted((r for r in realizations if r["model"] == model), key=lambda r: r["E0"])
        gaps = [r["rolled_minus_tf"] for r in rows]
        arrived = all(g is not None for g in gaps)
        worst = max((abs(g) for g in gaps if g is not None), default=float("nan"))
        pose = max(max(r["max_position_error_m"], r["max_angle_error_rad"]) for r in rows)
        holds = arrived and worst <= tol.REALIZATION_TIME_TOL and pose <= tol.REALIZATION_POSE_TOL
        detached = [r for r in rows if r["detaches"]]
        evidence = (
            "t_rolled - t_f [s] per case: "
            + "; ".join(
                f"{_e(r['E0'])} J: {'never arrives' if g is None else f'{g:+.3g}'}"
                for r, g in zip(rows, gaps, strict=True)
            )
            + f"; pose rebuilt from the centrodes within {pose:.2g} (m, rad); min F_N rolled "
            "[N]: " + "; ".join(f"{_e(r['E0'])} J: {_e(r['min_F_N_rolled'])}" for r in rows)
        )
        where = (
            f"all cases, |t_rolled - t_f| <= {worst:.2g} s"
            if holds
            else f"the rolled disk misses t_f by up to {worst:.3g} s"
        )
        if detached:
            where += "; on a one-sided track the disk detaches (F_N < 0) at " + ", ".join(
                f"{_e(r['E0'])} J" for r in detached
            )
        claims.append(
            Claim(
                f"the extremal is realized by its centrodes (model {model})",
                "title; Section 2 (eqs. 42-44)",
                evidence,
                verdict(holds),
                where,
            )
        )
    return claims


def check_all(summaries, curves, realizations=()) -> list[Claim]:
    """All checked statements, in the order of the paper's text."""
    p = [lambda r, i=i: r["p_final"][i] for i in range(3)]
    return [
        monotone(
            summaries,
            lambda r: r["tf"],
            True,
            "t_f falls as E0 rises",
            "Table 1 text",
            "t_f [s]",
        ),
        monotone(
            summaries,
            p[0],
            False,
            "the horizontal final speed p1(t_f) rises with E0",
            "Table 1 text",
            "p1(t_f) [m/s]",
        ),
        rises_then_falls(
            summaries,
            p[1],
            "the vertical final speed p2(t_f) first rises, then falls with E0",
            "Table 1 text",
            "p2(t_f) [m/s]",
        ),
        monotone(
            summaries,
            p[2],
            False,
            "the final angular speed p3(t_f) rises with E0",
            "Table 1 text",
            "p3(t_f) [rad/s]",
        ),
        kelley_everywhere(summaries),
        reaction_zero_at_critical(summaries),
        *reaction_decreases(summaries, curves),
        *friction_unbounded(summaries),
        *realized_by_centrodes(list(realizations)),
    ]
