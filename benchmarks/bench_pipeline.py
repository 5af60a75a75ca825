"""Section ``pipeline``: the whole workflow in a fresh copy of the repository, wall and CPU time.

``snakemake -j2`` from clean (the default target: the replication, its audit and its
manifest; the C integrator compiled once, as on a fresh machine), then a
no-op rerun; and from clean for the paper's artifacts alone (Table 1 with its diff, Figures
2-6), without the audit the default target adds. The CPU time (user + system of every process)
does not depend on what else the machine runs: on 2 idle cores the wall time of a
well-parallelised run approaches half of it.
"""

from __future__ import annotations

from common import SNAKEMAKE, clean, copy_repo, interleaved, loads, repo_env, row, spread

from brachistochrone.core import catalog

SECTION = "pipeline"
#: The paper's run's folders (the catalog's placeholders ``{results}``, ``{figures}`` and,
#: for the configured model's paper, ``{figtree}``).
PAPER_RUN = {"results": "results", "figures": "paper_figures", "figtree": "paper_figures"}
#: The paper's artifacts alone: Table 1 with its diff and Figures 2-6.
PAPER_TARGETS = (
    catalog.TABLE1.pattern.format(**PAPER_RUN),
    catalog.TABLE1_VS_PAPER.pattern.format(**PAPER_RUN),
    *(e.pattern.format(**PAPER_RUN, ext=x) for e in catalog.PAPER_FIGURES for x in e.exts),
)


def run(context) -> list[dict]:
    repo = copy_repo(context.tmp / "pipeline")
    env = repo_env(repo)  # the integrator compiled into the copy's .snakemake, which clean empties
    commands = {
        "full": (repo, [SNAKEMAKE, "-j2"], env),
        "noop": (repo, [SNAKEMAKE, "-j2"], env),
        "paper": (repo, [SNAKEMAKE, *PAPER_TARGETS, "-j2"], env),
    }

    def fresh(name):
        if name != "noop":
            clean(repo)

    samples = interleaved(commands, context.slow_runs, prepare=fresh)
    rows = []
    for name, item in (
        ("full", "snakemake -j2 from clean (full replication, default target)"),
        ("noop", "snakemake -j2 no-op rerun"),
        ("paper", "snakemake -j2 from clean, paper artifacts only (Table 1, Figures 2-6)"),
    ):
        runs = samples[name]
        cpu = spread(s.cpu for s in runs)[0]
        detail = f"CPU {cpu:.1f} s (user + system, median); {loads(runs)}"
        stats = spread(s.wall for s in runs)
        rows.append(row(SECTION, item, "", len(runs), stats, detail=detail))
    return rows
