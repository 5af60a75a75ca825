"""The system of a run: which description the configuration's key ``system`` names, with the
parameter values the user set, and the variants of its equations that the run solves.

The paper's run is the system ``config/systems/paper.yaml`` (the default): its parameters are
the configuration's ``params`` and ``boundary`` as they always were, and its models are those
its file names (its derived equations ``consistent`` and its variant ``as_printed``), the
configured ``model`` (default ``as_printed``) in the main tree. Any other description is *a
system of the user's*: its parameters are the description's values with those the user set
under ``params`` (by the description's names) in their place, the main tree solves the
variant the user set as ``model`` (default: the derived equations, named by the file's key
``derived``), and every other variant the file declares lives in a tree of its own. Its maps
and curves are those the user configures, over its parameters by name and of its variants
(:meth:`RunSystem.schema_for`; the default maps are the paper's: :meth:`RunSystem.fill`).
Whether a description is the paper's is decided by its bytes (the SHA-256 of ``paper.yaml``):
a copy is the paper's too.

A description that is not allowed, a parameter it does not have or a value it refuses, and a
``model`` that is not one of its variants are refused here, with the CLI's one-line messages
(:func:`brachistochrone.core.description.load`), before any job; :func:`run_system` raises
:class:`~.validate.ConfigError`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from ..core.defaults import DEFAULTS
from ..core.description import DescriptionError, SystemDescription, load, with_values
from ..core.expressions import first_line
from ..core.params import MODELS
from ..core.system import paper_description
from .validate import ConfigError

#: The paper's system, relative to the workflow's repository (the default of key ``system``).
PAPER_SYSTEM = DEFAULTS["system"]
#: Where a system's energy sweep starts when no energy of the run is a number: this far [J]
#: above the potential energy of the start (below it there is no motion, eq. 12).
SWEEP_ABOVE_POTENTIAL = 1.0


@dataclass(frozen=True)
class RunSystem:
    """The system of one run (module docstring).

    ``file`` is the description as the rules name it (an input of each job that derives or
    solves), ``description`` the description with ``values`` set, ``paper`` whether it is
    the paper's system, ``models`` the run's variants, the main tree's first.
    """

    file: str
    description: SystemDescription
    values: dict = field(default_factory=dict)
    paper: bool = True
    models: tuple = MODELS

    @property
    def name(self) -> str:
        return self.description.name

    @property
    def main(self) -> str:
        return self.models[0]

    def problem(self, model: str | None = None):
        """The :class:`~brachistochrone.core.system.System` of ``model`` (default: the main
        tree's) at the run's values (a system of the user's)."""
        from ..core.system import System

        return System(self.description, model or self.main)

    def schema_view(self, config: dict) -> dict:
        """``config`` as the schema checks it in a run of a system of the user's: params,
        boundary and model as the defaults (the description checks the system's own, and a
        system's parameter need not be one of the paper's)."""
        view = dict(config)
        view.update({key: DEFAULTS[key] for key in ("params", "boundary", "model")})
        return view

    def schema_for(self, schema: dict) -> dict:
        """The schema a configuration of this run is checked against: ``schema`` itself for
        the paper's system; for a system of the user's, its maps over its own parameters
        (:func:`.schema.with_parameter_names`) and of its own variants (its ``models``)."""
        from .schema import with_parameter_names

        if self.paper:
            return schema
        out = with_parameter_names(schema, self.description.parameters, self.name)
        maps = out["properties"]["maps"]["properties"]
        for section in ("grids", "curves"):
            models = maps[section]["additionalProperties"]["properties"]["models"]["items"]
            models.update(enum=list(self.models), description=f"the variants of system {self.name}")
        return out

    def fill(self, config: dict, given: Mapping) -> tuple:
        """Set, in ``config``, the energies of a system of the user's that the user did not
        set and whose defaults are the paper's disk's: the sweep and the search for the
        critical energy start at the lowest number among ``energies`` (where there is none,
        1 J above the potential energy of the start,
        :attr:`~brachistochrone.core.system.System.initial_potential`), and Figure 6 draws
        the run's own energies. Its maps and curves are only those the user set (``given``):
        the defaults' are the paper's, over its parameters and its two models
        (:meth:`no_maps`). Returns the keys set (``section.key``) from the energies."""
        if self.paper:
            return ()
        own = given.get("maps", {})
        config["maps"] = {
            **config["maps"],
            "grids": dict(own.get("grids", {})),
            "curves": dict(own.get("curves", {})),
        }
        numbers = [e for e in config["energies"] if isinstance(e, (int, float))]
        floor = max(self.problem().initial_potential, 0.0) + SWEEP_ABOVE_POTENTIAL
        low = min(numbers) if numbers else floor
        filled = []
        for section, key, value in (
            ("sweep", "low", low),
            ("critical", "search_start", low),
            ("figures", "centrode_energies", config["energies"]),
        ):
            if key not in given.get(section, {}):
                config[section] = {**config[section], key: value}
                filled.append(f"{section}.{key}")
        return tuple(filled)

    def no_maps(self) -> str:
        """Why the target ``maps`` of a system of the user's with no maps configured stops
        before any job, and how to give one (one line)."""
        names = ", ".join(self.description.parameters)
        return (
            f"target maps: system {self.name} has no maps configured (the default maps are "
            f"the paper's, over its parameters and its models {' and '.join(MODELS)}); give "
            "maps.grids or maps.curves over its parameters "
            f"({names}) and its models ({', '.join(self.models)}) in a config file "
            "(config/README.md, section maps)"
        )

    def parameter_values(self) -> dict:
        """``name -> value`` of every parameter of the run's system at the run's values (the
        point a map marks; plain data, for Snakemake's ``params``)."""
        return {name: float(v) for name, v in self.description.values().items()}

    def parameter_units(self) -> dict:
        """``name -> unit`` of every parameter of the run's system, as its description
        writes it (the axes of a map; plain data, for Snakemake's ``params``)."""
        return {name: p.unit for name, p in self.description.parameters.items()}

    def points(self) -> list:
        """``[name, xi, eta]`` of each point of the body in its frame [m], at the run's
        values (plain data, for Snakemake's ``params``)."""
        from ..core.system import body_points

        return [list(point) for point in body_points(self.description)]

    def record(self) -> dict:
        """``{name, sha256, parameters}``: the system of the run and its values by name, as
        every record of a solve names it."""
        desc = self.description
        return {"name": desc.name, "sha256": desc.sha256, "parameters": desc.values()}

    def sensitivity_units(self) -> list:
        """``[name, unit]`` of each parameter the run's sensitivities are taken with, over
        its variants (:func:`~brachistochrone.core.system.sensitivity_parameters`: the
        paper's M, m0, k, v_r, R, g and a for the paper's disk, else the system's own), with
        the description's unit, then ``E0`` in J (plain data, for Snakemake's ``params``)."""
        from ..core.params import Params
        from ..core.system import System, sensitivity_parameters

        problems = [Params()] if self.paper else [System(self.description, m) for m in self.models]
        names = {}
        for problem in problems:
            names.update(dict.fromkeys(sensitivity_parameters(problem)))
        declared = self.description.parameters
        return [[name, declared[name].unit] for name in names] + [["E0", "J"]]

    def as_params(self) -> dict:
        """What a job needs to rebuild the system: the parameter values set by name (plain
        data, for Snakemake's ``params``)."""
        return dict(self.values)


def run_system(config: dict, given: Mapping, home: Path, where) -> RunSystem:
    """The :class:`RunSystem` of ``config`` (merged with the defaults), the user's own
    settings ``given`` (the keys the user set, in a config file or on the command line) and
    the workflow's repository ``home``; ``where(relative)`` names a file of the repository as
    the rules name their inputs.

    Raises
    ------
    ConfigError
        One line for a description that is not allowed, a parameter or value it refuses, or a
        model it does not have.
    """
    named = config.get("system", PAPER_SYSTEM)
    if not isinstance(named, str) or not named:
        raise ConfigError(
            [
                f"system = {named!r} is not allowed; allowed: the path of a system "
                "description (config/systems/README.md)"
            ]
        )
    if Path(named).is_absolute() or Path(named).is_file():
        file, rule_file = Path(named), named
    else:  # a file of the workflow's own (config/systems/...), also in a module
        file, rule_file = home / named, where(named)
    try:
        desc = load(file)
    except OSError as exc:
        raise ConfigError([f"system = {named!r}: {exc.strerror}"]) from None
    except DescriptionError as exc:
        raise ConfigError([f"system = {named!r}: {first_line(exc)}"]) from None
    if desc.sha256 == paper_description().sha256:
        variants = desc.model_variants
        models = (config["model"], *(m for m in variants if m != config["model"]))
        sections = {**config.get("params", {}), **config.get("boundary", {})}
        values = {name: sections[name] for name in desc.parameters if name in sections}
        try:  # the paper's values are the configuration's params and boundary, by name
            desc = with_values(desc, values)
        except DescriptionError:
            pass  # the schema refuses them below, key by key, in the configuration's words
        return RunSystem(rule_file, desc, paper=True, models=models)
    if "boundary" in given:
        raise ConfigError(
            [
                f"boundary = {given['boundary']!r} is not allowed for system {desc.name}; "
                "allowed: none (its final position is the description's `final`: set its "
                "parameters under params)"
            ]
        )
    values = dict(given.get("params", {}))
    problems = []
    for name, value in values.items():
        try:
            with_values(desc, {name: value})
        except DescriptionError as exc:
            why = first_line(exc).removeprefix(f"{desc.name}: ")
            problems.append(f"params.{name} = {value!r} (system {desc.name}): {why}")
    if problems:
        raise ConfigError(problems)
    try:  # each value is allowed alone; together they may still not be (a mass <= 0)
        desc = with_values(desc, values)
    except DescriptionError as exc:
        raise ConfigError([f"params = {values!r}: {first_line(exc)}"]) from None
    variants = desc.model_variants
    main = given.get("model", desc.derived)
    if main not in variants:
        raise ConfigError(
            [
                f"model = {main!r} is not allowed for system {desc.name}; allowed: "
                + ", ".join(variants)
                + " (its variants: the derived equations and those the file declares)"
            ]
        )
    models = (main, *(v for v in variants if v != main))
    return RunSystem(rule_file, desc, values, False, models)


def checked_run(config: dict, given: Mapping, schema: dict, home: Path, where) -> RunSystem:
    """The :class:`RunSystem` of ``config``, its defaults for a system of the user's filled in
    (:meth:`RunSystem.fill`) and the whole configuration checked (:func:`.validate.check`):
    the paper's against the schema and the paper's params, a system's against the schema
    (its own params, boundary and model by :func:`run_system`) and the system. A key that
    :meth:`~RunSystem.fill` derived from ``energies`` is not refused a second time: the
    energy it came from is.

    Raises
    ------
    ConfigError
        One line per violation.
    """
    from .validate import check

    system = run_system(config, given, home, where)
    filled = system.fill(config, given)
    view = config if system.paper else system.schema_view(config)
    try:
        check(view, system.schema_for(schema), problem=None if system.paper else system.problem())
    except ConfigError as error:
        kept = [p for p in error.problems if not any(p.startswith(f"{k}") for k in filled)]
        raise ConfigError(kept or error.problems) from None
    return system
