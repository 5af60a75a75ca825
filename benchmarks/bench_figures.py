"""Section ``figures``: each figure rule's job time with 1, 10 and 100 cases.

For each number of cases, a configuration of that many energies in [10, 201] J (always with
Figure 6's centrode cases), built once, then the figure rules forced ``runs`` times on one
core; each job's wall time is Snakemake's own record of it (``.snakemake/metadata``: start to
end, the interpreter's start and the imports included).
"""

from __future__ import annotations

import base64
import json
import re
import statistics

import numpy as np
import yaml
from common import ROOT, SNAKEMAKE, clean, copy_repo, measure, repo_env, row

from brachistochrone.core import catalog

SECTION = "figures"
#: The workflow's rules file of the paper's figures.
FIGURE_RULES = ROOT / "workflow" / "rules" / "figures.smk"
#: The energies a configuration of ``n`` cases spreads over [J].
LOW, HIGH = 10, 201
#: The figures timed: the configured model's paper (its figure folder ``{figtree}``).
TARGETS = tuple(
    e.pattern.format(figtree="paper_figures", ext=x) for e in catalog.PAPER_FIGURES for x in e.exts
)


def figure_rules() -> list[str]:
    return re.findall(r"^rule (\w+):", FIGURE_RULES.read_text(), flags=re.MULTILINE)


def energies_for(n: int, centrodes) -> list:
    """About ``n`` integer energies in [LOW, HIGH] J, always with the centrode cases."""
    if n == 1:
        return list(centrodes[:1])
    return sorted({int(round(e)) for e in np.linspace(LOW, HIGH, n)} | set(centrodes))


def job_times(repo) -> dict:
    """The latest job duration of the rule of each PDF of :data:`TARGETS`, by rule, from
    Snakemake's records [s]."""
    out = {}
    for target in TARGETS:
        if target.endswith(".pdf"):
            name = base64.b64encode(target.encode()).decode()
            data = json.loads((repo / ".snakemake" / "metadata" / name).read_text())
            out[data["rule"]] = data["endtime"] - data["starttime"]
    return out


def run(context) -> list[dict]:
    rules = figure_rules()
    base = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())  # the workflow's
    centrodes = base.get("figures", {}).get("centrode_energies", [])
    repo = copy_repo(context.tmp / "figures")
    env = repo_env(repo, context.tmp / "figures-cache")  # compiled once for every size
    rows = []
    for n in context.figure_cases:
        clean(repo)
        config = dict(base, energies=energies_for(n, centrodes))
        if "figures" in config:
            shown = centrodes[:1] if n == 1 else centrodes
            config["figures"] = dict(config["figures"], centrode_energies=shown)
        path = repo / "config" / f"bench_{n}.yaml"
        path.write_text(yaml.safe_dump(config, sort_keys=False))
        measure([SNAKEMAKE, *TARGETS, "-j2", "--configfile", path], repo, env)
        samples = {rule: [] for rule in rules}
        for _ in range(context.slow_runs):
            forced = ("--configfile", path, "--forcerun", *rules, "--", *TARGETS)
            measure([SNAKEMAKE, "-j1", *forced], repo, env)
            for rule, seconds in job_times(repo).items():
                samples[rule].append(seconds)
        for rule in rules:
            xs = samples[rule]
            stats = (statistics.median(xs), min(xs), max(xs))
            count = len(config["energies"])
            cases = f"{count} case" if count == 1 else f"{count} cases"
            rows.append(row(SECTION, f"rule {rule} (job wall time)", cases, len(xs), stats))
    return rows
