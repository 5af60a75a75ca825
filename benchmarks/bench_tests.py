"""Section ``tests``: the test tiers as a developer runs them in the repository (venv present).

``make test`` (the lint gates and every test, as CI runs it) and ``make test-fast`` (the unit
and property tests), each alternating with the trivial 40-rule workflow's full run from clean,
so that the times can be read against the machine of the moment; each against issue 18's
limit (:data:`TEST_TIERS`). Not among the default sections: each ``make test`` takes minutes.
"""

from __future__ import annotations

from common import (
    ROOT,
    SNAKEMAKE,
    TRIVIAL_RULES,
    clean,
    interleaved,
    loads,
    plain_env,
    row,
    spread,
    trivial_workflow,
)

SECTION = "tests"
#: make target -> its time limit [s] (issue 18: make test within 4 minutes, make test-fast
#: within one).
TEST_TIERS = {"test": 240.0, "test-fast": 60.0}


def run(context) -> list[dict]:
    trivial = trivial_workflow(context.tmp / "trivial-tests")
    rows = []
    for tier, limit in TEST_TIERS.items():
        samples = interleaved(
            {
                "ours": (ROOT, ["make", tier], plain_env()),
                "trivial": (trivial, [SNAKEMAKE, "-j2"], plain_env()),
            },
            context.test_runs,
            prepare=lambda name: clean(trivial),
        )
        ours = [s.wall for s in samples["ours"]]
        stats = spread(ours)
        base = spread(s.wall for s in samples["trivial"])[0]
        within = sum(t <= limit for t in ours)
        detail = (
            f"{stats[0] / base:.0f}x the trivial {TRIVIAL_RULES}-rule workflow's full run "
            f"({base:.2f} s); target <= {limit:.0f} s: "
            f"{'met' if stats[0] <= limit else 'missed'} (median), {within} of {len(ours)} runs "
            f"within; runs {', '.join(f'{t:.0f}' for t in ours)} s; "
            f"{loads(samples['ours'] + samples['trivial'])}"
        )
        rows.append(row(SECTION, f"make {tier}", "", len(ours), stats, detail=detail))
    return rows
