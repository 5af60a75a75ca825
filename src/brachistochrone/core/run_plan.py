"""The run plan: what one run makes, its folders, model trees and cases, and so every path of
every artifact of the run (:class:`RunPlan`, :func:`artifacts`).

The kinds of artifact are the catalog's (:mod:`.catalog`: each kind's path pattern, layout and
scope); the plan fills their placeholders for one run. The rules' inputs and outputs, the
default target (rule ``all``), the manifest and the run's summary are the plan's paths.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field

from .cases import own_cases
from .catalog import (
    DEFAULT_SCOPES,
    DIRECT_BOUNDED,
    DIRECT_MULTISTART_CHUNK,
    ENTRIES,
    MAP_CHUNK,
    Artifact,
)
from .params import MODELS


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
    #: Whether the run's system is the paper's (its two models, the paper's claims).
    paper_system: bool = True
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
            "paper_system": lambda: self.paths(entry, **exts) if self.paper_system else [],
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
