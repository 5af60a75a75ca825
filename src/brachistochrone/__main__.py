"""Command line: one case, or one critical energy, solved without Snakemake, printed as JSON.

    python -m brachistochrone solve 90 --k 0.2
    python -m brachistochrone critical --k 0.2 --R 0.6
    python -m brachistochrone solve --help
    python -m brachistochrone --version

Every field of :class:`~brachistochrone.core.params.Params` is an option of ``solve`` and of
``critical`` (the names of the configuration's ``params`` and ``boundary`` keys). The exit
status is 0 for a converged solve, 1 for a failed one (its JSON is printed all the same, with
``success: false``), and 2 for input that is not allowed; a failure is one line on stderr,
never a traceback. A parameter set with no motion at E0 fails (status 1) with the physical
reason as that line, naming the parameter and the bound it breaks (before the model is derived
where the parameters alone show it); so does one without a critical energy (the disk detaches
at every energy, or never below the search's highest energy).
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.metadata
import json
import math
import sys

from .core.defaults import DEFAULTS
from .core.params import MODELS, Params

PROG = "python -m brachistochrone"

#: Params field -> (unit, what it is, the values allowed: "> 0", ">= 0", "!= 0" or "any"), as
#: in workflow/schemas/config.schema.yaml (tests/test_cli.py checks that they agree).
FIELDS = {
    "M": ("kg", "disk mass, eq. (40)", "> 0"),
    "m0": ("kg", "initial mass of each point A, B, eq. (1)", "> 0"),
    "k": ("kg/s", "mass rate of each point, m = m0 - k t, eq. (1)", ">= 0"),
    "v_r": ("m/s", "relative speed of the expelled particles, eq. (2)", ">= 0"),
    "R": ("m", "disk radius, eq. (4)", "> 0"),
    "g": ("m/s^2", "gravitational acceleration, eq. (18)", "> 0"),
    "a": ("m", "length scale of the final position, eq. (13)", "> 0"),
    "q1_final_over_a": ("-", "final q1 in units of a, eq. (13)", "any"),
    "q2_final": ("m", "final q2, eq. (13)", "any"),
    "q3_final_over_pi": ("-", "final q3 in units of pi, eq. (13)", "!= 0"),
}
ALLOWED = {
    "> 0": lambda x: x > 0,
    ">= 0": lambda x: x >= 0,
    "!= 0": lambda x: x != 0,
    "any": lambda x: True,
}


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (no usage block)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def finite(text: str) -> float:
    """A finite number (argparse type)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def version() -> str:
    try:
        return importlib.metadata.version("brachistochrone")
    except importlib.metadata.PackageNotFoundError:
        return "(not installed: pip install -e .)"


def parser() -> Parser:
    top = Parser(prog=PROG, description=__doc__.split("\n", 1)[0], allow_abbrev=False)
    top.add_argument("--version", action="version", version=f"brachistochrone {version()}")
    commands = top.add_subparsers(dest="command", required=True, parser_class=Parser)
    solve = commands.add_parser(
        "solve",
        help="solve the brachistochrone TPBVP for one initial energy, print the result as JSON",
        description="Solve the brachistochrone TPBVP of the variable-mass disk for the initial "
        "energy E0 (cold start: straight-line guess, continuation in E0) and print E0, tf, "
        "p_final, success, status, message, residuals, nit, nfev, params and backend as JSON. "
        "The parameters default to the paper's (eq. 40, boundary conditions eqs. 12-13).",
        allow_abbrev=False,
    )
    solve.add_argument("E0", type=finite, help="initial mechanical energy [J], > 0 (eq. 12)")
    add_parameters(solve)
    solve.add_argument(
        "--points",
        type=int,
        default=2001,
        metavar="N",
        help="points of the dense trajectory, uniform in t, >= 2; not printed, but they are "
        "integrated (default: %(default)s)",
    )
    critical = commands.add_parser(
        "critical",
        help="locate the critical energy (min_t F_N = 0), print it and its extremal as JSON",
        description="Locate the critical energy E0c of the variable-mass disk, where the "
        "normal reaction of the fixed centrode first reaches zero (min_t F_N = 0, the paper's "
        "row 7), by Newton's method on min_t F_N |v_b| with exact derivatives, from any "
        "parameter set (where the disk detaches at the search start already, the search first "
        "looks for energies where it rolls), and print E0c, t_star (where F_N vanishes), "
        "F_N_min, the extremal there (tf, p_final), bracket, evaluations, success, message, "
        "params and backend as JSON. The parameters default to the paper's (eq. 40).",
        allow_abbrev=False,
    )
    add_parameters(critical)
    search = DEFAULTS["critical"]
    critical.add_argument(
        "--search_start",
        type=finite,
        default=search["search_start"],
        metavar="J",
        help="energy where the search starts [J], > 0 (default: %(default)s)",
    )
    critical.add_argument(
        "--growth",
        type=finite,
        default=search["growth"],
        metavar="X",
        help="factor of the upward steps while min_t F_N still rises with E0, > 1 "
        "(default: %(default)s)",
    )
    return top


def add_parameters(command: Parser) -> None:
    """The options of the parameters, the model and the backend, on a subcommand."""
    from .solving.shooting import BACKENDS, DEFAULT_BACKEND, SCIPY_SLOWDOWN

    defaults = Params()
    for name, (unit, what, allowed) in FIELDS.items():
        bound = "" if allowed == "any" else f", {allowed}"
        command.add_argument(
            f"--{name}",
            type=finite,
            default=getattr(defaults, name),
            metavar=unit if unit != "-" else "X",
            help=f"{what} [{unit}]{bound} (default: %(default)s)",
        )
    command.add_argument(
        "--model",
        choices=MODELS,
        default=defaults.model,
        help="model variant: as_printed is eq. (18) as printed (Table 1's), consistent lets "
        "the control moment act through (M + 2m) R^2 (default: %(default)s)",
    )
    command.add_argument(
        "--backend",
        choices=BACKENDS,
        default=DEFAULT_BACKEND,
        help="integrator of the shooting: native (C, compiled at run time), scipy (solve_ivp, "
        f"no compiler, ~{SCIPY_SLOWDOWN}x slower), auto: native if a C compiler works or its "
        "library is cached, else scipy (default: %(default)s)",
    )


def check(args, cli: Parser) -> Params:
    """The parameters of ``args``; a value that is not allowed ends with a one-line error."""
    if args.command == "solve":
        if not args.E0 > 0:
            cli.error(f"E0 = {args.E0!r} J is not allowed; allowed: a number > 0")
        if args.points < 2:
            cli.error(f"--points = {args.points} is not allowed; allowed: an integer >= 2")
    else:
        if not args.search_start > 0:
            cli.error(
                f"--search_start = {args.search_start!r} [J] is not allowed; allowed: a number > 0"
            )
        if not args.growth > 1:
            cli.error(f"--growth = {args.growth!r} is not allowed; allowed: a number > 1")
    for name, (unit, _what, allowed) in FIELDS.items():
        value = getattr(args, name)
        if not ALLOWED[allowed](value):
            cli.error(f"--{name} = {value!r} [{unit}] is not allowed; allowed: a number {allowed}")
    return Params(model=args.model, **{name: getattr(args, name) for name in FIELDS})


def as_json(value):
    """JSON-ready: tuples as lists, non-finite floats as null."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, (list, tuple)):
        return [as_json(v) for v in value]
    if isinstance(value, dict):
        return {k: as_json(v) for k, v in value.items()}
    return value


def solve_command(args, cli: Parser) -> int:
    from .api import solve
    from .numeric.native import NativeBuildError
    from .solving.extremal import refusal
    from .solving.result import PHYSICALLY_INFEASIBLE, SolveError
    from .solving.shooting import choose_backend
    from .symbolic.compile import compile_model

    params = check(args, cli)
    result, backend = refusal(args.E0, params), args.backend
    try:
        if result is None:
            compiled = compile_model(params.model)
            backend = choose_backend(args.backend, compiled)
            result = solve(
                args.E0, params, compiled=compiled, n_points=args.points, backend=backend
            )
            result.y  # noqa: B018  (the trajectory is integrated, as --points promises)
    except (NativeBuildError, SolveError, ValueError) as exc:
        print(f"{cli.prog}: error: {first_line(exc)}", file=sys.stderr)
        return 1
    fields = ("E0", "tf", "p_final", "success", "status", "message", "residuals", "nit", "nfev")
    record = {name: getattr(result, name) for name in fields}
    record.update(params=dataclasses.asdict(params), backend=backend)
    print(json.dumps(as_json(record), indent=2, allow_nan=False))
    if result.status == PHYSICALLY_INFEASIBLE:
        print(f"{cli.prog}: error: {result.message}", file=sys.stderr)
        return 1
    if not result.success:
        print(
            f"{cli.prog}: error: no converged solution at E0 = {args.E0!r} J: {result.message}",
            file=sys.stderr,
        )
        return 1
    return 0


def critical_command(args, cli: Parser) -> int:
    from .core.solver_setting import SolverSetting
    from .numeric.native import NativeBuildError
    from .solving.critical import find_critical_energy
    from .solving.result import SolveError
    from .solving.shooting import choose_backend
    from .symbolic.compile import compile_model

    params = check(args, cli)
    try:
        compiled = compile_model(params.model)
        backend = choose_backend(args.backend, compiled)
    except (NativeBuildError, ValueError) as exc:
        print(f"{cli.prog}: error: {first_line(exc)}", file=sys.stderr)
        return 1
    nan = math.nan
    record = {
        "E0c": nan, "t_star": nan, "F_N_min": nan, "tf": nan, "p_final": [nan] * 3,
        "bracket": [nan, nan], "evaluations": 0, "success": False, "message": "",
    }  # fmt: skip
    try:
        found = find_critical_energy(
            params, compiled, args.search_start, args.growth,
            solver=SolverSetting(backend=backend),
        )  # fmt: skip
    except (SolveError, ArithmeticError, ValueError) as exc:
        record["message"] = first_line(exc)
    else:
        record.update(
            E0c=found.E0c, t_star=found.t_star, F_N_min=found.F_N_min, tf=found.solution.tf,
            p_final=list(found.solution.p_final), bracket=list(found.bracket),
            evaluations=found.evaluations, success=True, message="converged",
        )  # fmt: skip
    record.update(params=dataclasses.asdict(params), backend=backend)
    print(json.dumps(as_json(record), indent=2, allow_nan=False))
    if not record["success"]:
        print(f"{cli.prog}: error: {record['message']}", file=sys.stderr)
        return 1
    return 0


def first_line(exc: BaseException) -> str:
    """The first line of an error's message (its type where it has none)."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def main(argv=None) -> int:
    cli = parser()
    args = cli.parse_args(argv)
    if args.command == "critical":
        return critical_command(args, cli)
    return solve_command(args, cli)


if __name__ == "__main__":
    sys.exit(main())
