"""Command line: one case, or one critical energy, solved without Snakemake, printed as JSON.

    python -m brachistochrone solve 90 --k 0.2
    python -m brachistochrone critical --k 0.2 --R 0.6
    python -m brachistochrone solve 90 --system config/systems/paper.yaml --set k=0.2
    python -m brachistochrone derive --system config/systems/paper.yaml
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

With ``--system FILE`` (a description, ``config/systems/README.md``) ``solve`` and
``critical`` solve that system instead: its derived equations (eqs. 3-17), or with
``--model as_printed`` eq. (18) as printed where the file declares it; ``--set NAME=VALUE``
sets a parameter of the file (a number, checked again as the file's values are), and the
options of the paper's parameters (``--M`` ...) are refused. The JSON adds
``system: {name, sha256, parameters}`` (the values used). A description that is not allowed
exits 2 with its one line before anything runs; the first solve of a system says on stderr
that it derives and compiles it (seconds, then cached). ``derive --system FILE`` checks the
file and writes the derivation of each variant to ``--out`` (default
``results/systems/<name>/``): ``<variant>.md`` (the derived formulas, eqs. 16-39) and
``<variant>.py`` (the generated code).

The module is ~450 lines: the three subcommands' options, their checks and the one-line
refusals of each are kept together, so that ``--help`` and the refusals have one source.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.metadata
import json
import math
import sys

from .core import meanings
from .core.defaults import DEFAULTS
from .core.description import DERIVED
from .core.expressions import first_line
from .core.params import MODELS, RULES, Params

PROG = "python -m brachistochrone"

#: The words of each bound of :data:`~brachistochrone.core.params.RULES` (a sign of paper.yaml).
BOUND_WORDS = {(): "any", ("exclusiveMinimum", 0): "> 0", ("minimum", 0): ">= 0"}


def _field(name: str) -> tuple[str, str, str]:
    """``(unit, what it is, the values allowed)`` of the option ``--name``: the unit, words and
    sign of the parameter in config/systems/paper.yaml (:mod:`brachistochrone.core.meanings`);
    q3_final_over_pi is not 0 (settings.validate's semantic check)."""
    bounds = tuple(x for item in RULES[name].bounds.items() for x in item)
    allowed = "!= 0" if name == "q3_final_over_pi" else BOUND_WORDS[bounds]
    return meanings.unit_text(meanings.unit(name)), meanings.phrase(name), allowed


#: Params field -> (unit, what it is, the values allowed: "> 0", ">= 0", "!= 0" or "any"), read
#: from config/systems/paper.yaml as the configuration's rules are (tests/test_cli.py checks
#: that they agree with the schema).
FIELDS = {name: _field(name) for name in RULES}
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


def assignment(text: str) -> tuple[str, float]:
    """``NAME=VALUE`` with a finite number (argparse type of ``--set``)."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise argparse.ArgumentTypeError(f"{text!r} is not NAME=VALUE")
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{text!r}: {value!r} is not a number (--set takes numbers only)"
        ) from None
    if not math.isfinite(number):
        raise argparse.ArgumentTypeError(f"{text!r}: {value!r} is not a finite number")
    return name.strip(), number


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
    derive = commands.add_parser(
        "derive",
        help="check a system description and write its derived equations",
        description="Check the system description FILE (config/systems/README.md), derive "
        "the singular-arc TPBVP of each of its variants (eqs. 3-17, then 20-39; seconds of "
        "sympy, then cached) and write, for each, <variant>.md (the derived formulas) and "
        "<variant>.py (the generated code) to --out; print the files written as JSON.",
        allow_abbrev=False,
    )
    derive.add_argument("--system", required=True, metavar="FILE", help="system description")
    derive.add_argument(
        "--out",
        metavar="DIR",
        default=None,
        help="folder of the documents (default: results/systems/<name>/)",
    )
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
            default=None,  # told apart from a value given, which --system refuses
            metavar=unit if unit != "-" else "X",
            help=f"{what}{bound} (default: {getattr(defaults, name)})",
        )
    command.add_argument(
        "--model",
        default=None,
        help=f"model variant, one of the paper's {', '.join(MODELS)} (config/systems/paper.yaml): "
        "as_printed is eq. (18) as printed (Table 1's), consistent lets the control moment act "
        f"through (M + 2m) R^2 (default: {defaults.model}); with --system: one of the file's "
        "(default: the equations derived from the file, named by its key derived, else "
        f"{DERIVED}; or a variant the file declares)",
    )
    command.add_argument(
        "--system",
        metavar="FILE",
        default=None,
        help="solve the system of this description (config/systems/README.md) instead of the "
        "paper's disk",
    )
    command.add_argument(
        "--set",
        type=assignment,
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="with --system: set the parameter NAME of the file to the number VALUE (repeatable)",
    )
    command.add_argument(
        "--backend",
        choices=BACKENDS,
        default=DEFAULT_BACKEND,
        help="integrator of the shooting: native (C, compiled at run time), scipy (solve_ivp, "
        f"no compiler, ~{SCIPY_SLOWDOWN}x slower), auto: native if a C compiler works or its "
        "library is cached, else scipy (default: %(default)s)",
    )


def check(args, cli: Parser):
    """The parameters of ``args`` (a :class:`Params`, or with ``--system`` a
    :class:`~brachistochrone.core.system.System`); a value that is not allowed ends with a
    one-line error (status 2) before anything runs."""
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
    if args.system is not None:
        return check_system(args, cli)
    if args.set:
        cli.error("--set is not allowed without --system; allowed: the options --M ... --a")
    if args.model is not None and args.model not in MODELS:
        cli.error(
            f"--model {args.model} is not allowed without --system; allowed: one of "
            + ", ".join(MODELS)
            + " (the paper's models)"
        )
    defaults = Params()
    for name, (unit, _what, allowed) in FIELDS.items():
        value = getattr(args, name)
        if value is None:
            setattr(args, name, getattr(defaults, name))
        elif not ALLOWED[allowed](value):
            cli.error(f"--{name} = {value!r} [{unit}] is not allowed; allowed: a number {allowed}")
    model = defaults.model if args.model is None else args.model
    return Params(model=model, **{name: getattr(args, name) for name in FIELDS})


def check_system(args, cli: Parser):
    """The :class:`~brachistochrone.core.system.System` of ``--system``, ``--set`` and
    ``--model``; a description, a name or a value that is not allowed ends with one line."""
    from .core.description import DescriptionError
    from .core.params import ParameterError
    from .core.system import system

    given = [f"--{name}" for name in FIELDS if getattr(args, name) is not None]
    if given:
        cli.error(
            f"{given[0]} is not allowed with --system; allowed: --set NAME=VALUE for a "
            "parameter of the system's file"
        )
    desc = load_system(args.system, cli)
    try:
        return system(desc, dict(args.set), args.model)
    except DescriptionError as exc:
        cli.error(f"--set: {first_line(exc)}")
    except ParameterError as exc:
        cli.error(f"--model: {first_line(exc)}")


def compile_for(params, cli: Parser):
    """The generated code of ``params`` (a system's derived and compiled on first use, which
    is said on stderr: it takes seconds)."""
    from .core.system import System
    from .symbolic.compile import compile_model, compile_system, system_cached

    if not isinstance(params, System):
        return compile_model(params.model)
    if not system_cached(params.description, params.variant):
        print(
            f"{cli.prog}: deriving and compiling the equations of system {params.name} "
            f"(variant {params.variant}): seconds, once (then cached)",
            file=sys.stderr,
        )
    return compile_system(params)


def spent_at_start(params) -> str | None:
    """Why a described system has no motion at any energy (a point spent at the start), or
    ``None``."""
    from .core.system import System

    if isinstance(params, System) and params.mass_depletion_time == 0:
        return f"no motion at any energy: point {params.depleted_point}'s mass runs out at t = 0 s"
    return None


def parameters_record(params) -> dict:
    """The ``params`` of the JSON (and, for a system, its ``system``)."""
    from .core.system import System

    if not isinstance(params, System):
        return {"params": dataclasses.asdict(params)}
    values = params.description.values()
    return {"params": {**values, "model": params.variant}, "system": params.as_record()}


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

    params = check(args, cli)
    result, backend = refusal(args.E0, params), args.backend
    try:
        if result is None:
            compiled = compile_for(params, cli)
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
    record.update(**parameters_record(params), backend=backend)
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
    from .solving.critical.energy import find_critical_energy
    from .solving.result import SolveError
    from .solving.shooting import choose_backend

    params = check(args, cli)
    nan = math.nan
    record = {
        "E0c": nan, "t_star": nan, "F_N_min": nan, "tf": nan, "p_final": [nan] * 3,
        "bracket": [nan, nan], "evaluations": 0, "success": False, "message": "",
    }  # fmt: skip
    spent = spent_at_start(params)
    if spent:  # no energy has a motion: said before the system is derived
        record.update(message=spent, **parameters_record(params), backend=args.backend)
        print(json.dumps(as_json(record), indent=2, allow_nan=False))
        print(f"{cli.prog}: error: {spent}", file=sys.stderr)
        return 1
    try:
        compiled = compile_for(params, cli)
        backend = choose_backend(args.backend, compiled)
    except (NativeBuildError, ValueError) as exc:
        print(f"{cli.prog}: error: {first_line(exc)}", file=sys.stderr)
        return 1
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
    record.update(**parameters_record(params), backend=backend)
    print(json.dumps(as_json(record), indent=2, allow_nan=False))
    if not record["success"]:
        print(f"{cli.prog}: error: {record['message']}", file=sys.stderr)
        return 1
    return 0


def load_system(path: str, cli: Parser):
    """The description at ``path``, or the parser's one-line error (status 2) naming it."""
    from .core.description import DescriptionError, load

    try:
        return load(path)
    except OSError as exc:
        cli.error(f"--system {path}: {exc.strerror}")
    except DescriptionError as exc:
        cli.error(f"--system {first_line(exc)}")


def derive_command(args, cli: Parser) -> int:
    from pathlib import Path

    from .core.system import safe_name
    from .symbolic.compile import derived_system

    desc = load_system(args.system, cli)
    out = Path(args.out) if args.out is not None else Path("results", "systems", safe_name(desc))
    try:  # before deriving, so that a folder it cannot make costs nothing
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        cli.error(f"--out {out}: {exc.strerror} (a folder is needed, made where missing)")
    written = {}
    for variant in desc.model_variants:
        found = derived_system(desc, variant)
        paths = (out / f"{variant}.md", out / f"{variant}.py")
        paths[0].write_text(found.document)
        paths[1].write_text(found.source)
        written[variant] = [str(path) for path in paths]
    record = {"system": {"name": desc.name, "sha256": desc.sha256}, "written": written}
    print(json.dumps(record, indent=2))
    return 0


def main(argv=None) -> int:
    cli = parser()
    args = cli.parse_args(argv)
    if args.command == "derive":
        return derive_command(args, cli)
    if args.command == "critical":
        return critical_command(args, cli)
    return solve_command(args, cli)


if __name__ == "__main__":
    sys.exit(main())
