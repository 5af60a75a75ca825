"""Figures 2-6 and their data: each figure rule on a small config, in a copy of the repository."""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import matplotlib
import numpy as np
import pytest
import sandbox

from brachistochrone.core import catalog
from brachistochrone.reporting import draw, plotting

FIGURES = ("fig2_controls", "fig3_reactions", "fig4_friction", "fig5_kelley", "fig6_centrodes")

SMALL = """\
energies: [90, 150]
solver: {rtol: 1.0e-12, atol: 1.0e-12, trajectory_points: 201}
analysis:
  grid_points: 201
  max_turn_deg: 2.0
  max_reaction_step: 0.01
  max_log_mu_step: 0.05
  mu_floor: 0.01
  max_rounds: 30
figures: {centrode_energies: [90, 150]}
"""


def snakemake(repo: Path, *args: str) -> subprocess.CompletedProcess:
    """Run snakemake in ``repo`` on the small config (``--configfile`` last: it takes a list).

    The jobs import the copy's package (``PYTHONPATH``), not the repository's editable install.
    """
    return sandbox.snakemake(repo, *args, "--configfile", "small.yaml")


def outputs(name):
    return [f"paper_figures/{name}.pdf", f"paper_figures/{name}.png"]


@pytest.fixture(scope="module")
def figure_run(small_run, tmp_path_factory):
    """A copy of the finished small run (its figures drawn by the pipeline), configured as it
    was (small.yaml is the small run's configuration)."""
    repo = sandbox.clone(small_run, tmp_path_factory.mktemp("figures"))
    (repo / "small.yaml").write_text(sandbox.SMALL_CONFIG)
    return repo


@pytest.mark.workflow
@pytest.mark.parametrize("name", FIGURES)
def test_figure_rule_writes_pdf_and_png(figure_run, name):
    pdf, png = (figure_run / p for p in outputs(name))
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 5000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000
    assert b"CreationDate" not in pdf.read_bytes()


@pytest.mark.workflow
def test_data_behind_the_figures(figure_run):
    for case in ("90", "150"):
        folder = figure_run / "results" / "cases" / f"E0={case}"
        for entry in (catalog.REACTIONS, catalog.KELLEY, catalog.CENTRODES):
            table = entry.read(folder / entry.pattern.rsplit("/", 1)[1])
            assert len(table["t"]) > 201  # the uniform grid plus its refinement
    rows = catalog.CLAIMS.read(figure_run / "results" / "claims.csv")
    verdicts = {r["claim"]: r["verdict"] for r in rows}
    assert verdicts["t_f falls as E0 rises"] == "holds"
    assert verdicts["Kelley's condition holds for every case (K positive definite)"] == "holds"
    # two cases cannot show a rise and a fall; no critical case among them
    assert verdicts["the vertical final speed p2(t_f) first rises, then falls with E0"] == (
        "not evaluated"
    )


@pytest.mark.workflow
def test_a_figure_builds_alone(figure_run, name="fig3_reactions"):
    """Asking for one figure runs its rule only (its inputs are up to date)."""
    others = {n: (figure_run / outputs(n)[0]).stat().st_mtime_ns for n in FIGURES if n != name}
    for path in outputs(name):
        (figure_run / path).unlink()
    proc = snakemake(figure_run, outputs(name)[0])
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert all((figure_run / p).exists() for p in outputs(name))
    log = proc.stdout + proc.stderr
    assert f"rule {name}:" in log
    assert not any(f"rule {n}:" in log for n in others)
    assert others == {n: (figure_run / outputs(n)[0]).stat().st_mtime_ns for n in others}


@pytest.mark.workflow
def test_same_data_same_bytes(figure_run, tmp_path):
    """Drawing a figure again from the same tables, in another process than the pipeline's
    job, gives its PDF and PNG bytes."""
    cases = figure_run / "results" / "cases"
    summaries = [cases / f"E0={c}" / "summary.json" for c in ("90", "150")]
    tables = [cases / f"E0={c}" / "reactions.csv" for c in ("90", "150")]
    pdf, png = tmp_path / "again.pdf", tmp_path / "again.png"
    draw.fig4_friction(
        [catalog.CASE_SUMMARY.read(p) for p in summaries],
        [catalog.REACTIONS.read(p) for p in tables],
        pdf,
        png,
    )
    made = figure_run / "paper_figures"
    assert pdf.read_bytes() == (made / "fig4_friction.pdf").read_bytes()
    assert png.read_bytes() == (made / "fig4_friction.png").read_bytes()


@pytest.mark.workflow
def test_style_stays_local(figure_run, tmp_path):
    before = dict(matplotlib.rcParams)
    cases = figure_run / "results" / "cases"
    draw.fig5_kelley(
        [catalog.CASE_SUMMARY.read(cases / "E0=90" / "summary.json")],
        [catalog.KELLEY.read(cases / "E0=90" / "kelley.csv")],
        tmp_path / "k.pdf",
        tmp_path / "k.png",
    )
    assert dict(matplotlib.rcParams) == before
    assert plotting.RC["font.size"] != before["font.size"]  # the style did differ


@pytest.mark.workflow
def test_centrode_case_outside_energies_is_solved_for_figure_6(tmp_path):
    repo = sandbox.copy_repo(tmp_path)
    small = SMALL.replace("centrode_energies: [90, 150]", "centrode_energies: [95]")
    (repo / "small.yaml").write_text(small)
    proc = snakemake(repo, "-n", "paper_figures/fig6_centrodes.pdf")
    assert proc.returncode == 0, proc.stderr[-3000:]
    log = proc.stdout + proc.stderr
    assert "case=95" in log and "case=150" not in log
    # a Table 1 with other energies does not need it
    proc = snakemake(repo, "-n", "paper_figures/table1.csv")
    assert proc.returncode == 0 and "case=95" not in proc.stdout + proc.stderr


def synthetic_realization(model: str, case: str, E0: float, tf: float, lead: float) -> tuple:
    """Summary and table of a rolled case, made up (the realization step is not in this tree):
    the body runs ``lead`` s ahead of ``sigma = t`` at the end, ``F_N`` a bump that the rolled
    motion exaggerates (not at all with no lead) and that reaches zero for a critical case with a
    lead."""
    t_rolled = tf - lead
    t = np.linspace(0.0, t_rolled, 301)
    sigma = t + lead * (t / t_rolled) ** 2
    bump = np.exp(-(((sigma - tf / 2) / (tf / 5)) ** 2))
    F_N_extremal = 100.0 + 600.0 * bump
    F_N = F_N_extremal * (1.0 + 5.0 * lead) - (5e3 * lead if case == "critical" else 0.0)
    table = {name: np.zeros_like(t) for name in catalog.ROLLED_MOTION.columns}
    table.update(t=t, sigma=sigma, F_N=F_N, F_N_extremal=F_N_extremal)
    detaches = bool(np.any(F_N <= 0.0))
    i = int(np.argmax(F_N <= 0.0))
    summary = {
        "model": model,
        "case": case,
        "E0": E0,
        "tf": tf,
        "t_rolled": t_rolled,
        "detaches": detaches,
        "t_detach": float(t[i]) if detaches else math.nan,
        "sigma_detach": float(sigma[i]) if detaches else math.nan,
    }
    return summary, table


@pytest.mark.slow
def test_realization_figure_is_deterministic(tmp_path):
    """Drawn twice from the same (synthetic) tables: identical bytes; cases must match."""
    cases = {
        "as_printed": (("90", 90.0, 0.57, 0.12), ("critical", 203.3, 0.35, 0.03)),
        "consistent": (("90", 90.0, 0.43, 0.0), ("critical", 132.8, 0.38, 0.0)),
    }
    made = {m: [synthetic_realization(m, *c) for c in cs] for m, cs in cases.items()}
    summaries = {m: [s for s, _t in made[m]] for m in made}
    tables = {m: [t for _s, t in made[m]] for m in made}
    assert summaries["as_printed"][1]["detaches"] and not summaries["consistent"][1]["detaches"]
    produced = []
    for run in ("a", "b"):
        pdf, png = tmp_path / f"{run}.pdf", tmp_path / f"{run}.png"
        draw.realization(summaries, tables, pdf, png)
        produced.append((pdf.read_bytes(), png.read_bytes()))
    assert produced[0][0][:5] == b"%PDF-" and produced[0][1][:8] == b"\x89PNG\r\n\x1a\n"
    assert b"CreationDate" not in produced[0][0]
    assert produced[0] == produced[1]
    summaries["consistent"] = summaries["consistent"][::-1]
    with pytest.raises(ValueError, match="cases differ"):
        draw.realization(summaries, tables, tmp_path / "c.pdf", tmp_path / "c.png")


def test_case_styles_tell_neighbours_apart():
    """One colour per case in config order; neighbours differ; the critical case is black."""
    records = [{"case": c} for c in ("10", "30", "60", "90", "150", "201", "critical")]
    styles = plotting.case_styles(records)
    colors = [matplotlib.colors.to_hex(s["color"]) for s in styles]
    assert len(set(colors)) == len(colors)
    assert colors[-1] == "#000000" and styles[-1]["zorder"] > 2
    assert colors[:6] == [c.lower() for c in plotting.CASE_PALETTE]
    # the critical case keeps its style wherever it is listed; the others keep their order
    moved = plotting.case_styles([records[-1], *records[:-1]])
    assert moved[0] == styles[-1] and moved[1:] == styles[:-1]
    many = plotting.case_styles([{"case": str(e)} for e in range(12)])
    assert len({matplotlib.colors.to_hex(s["color"]) for s in many}) == 12


def test_the_other_models_own_critical_case_is_styled_as_the_critical_one():
    """The corrected paper's Table 1 ends in ``own_critical`` (its model's own critical
    energy): black and labelled critical like ``critical``, so that the six numbered cases keep
    their palette colours in both models' figures."""
    paper = [{"case": c} for c in ("10", "30", "60", "90", "150", "201", "critical")]
    own = [{"case": c} for c in ("10", "30", "60", "90", "150", "201", "own_critical")]
    assert plotting.case_styles(own) == plotting.case_styles(paper)
    label = plotting.energy_label({"case": "own_critical", "E0": 132.77338804582217})
    assert label == "$E_0$ = 132.773 J (critical)"
