"""The figure of the printed model against the consistent one (issue 19): the same data give the
same bytes, it draws what it is given (each model's curves, critical energy and cases, the
cases above a model's critical energy hollow), and bad data fail with a message that names
the model and the key."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone.reporting import draw, plotting

#: Made-up critical energies [J] of the two models (the replication's are near these).
CRITICALS = {"as_printed": 203.3, "consistent": 132.8}
#: Made-up energies of the cases [J], as in Table 1.
ENERGIES = (10.0, 30.0, 60.0, 90.0, 150.0, 201.0)


def synthetic_sweep(E0c: float, points: int = 40) -> dict:
    """A sweep from 1 J to ``E0c``, downwards as the pipeline writes it: t_f falls, min F_N is
    a hump that reaches zero at ``E0c``."""
    E0 = np.linspace(E0c, 1.0, points)
    tf = 0.95 * (E0 / 1.0) ** -0.2
    hump = np.clip(np.sin(np.pi * (E0 - 1.0) / (E0c - 1.0)) * (1 - E0 / E0c), 0.0, None)
    min_F_N = 400.0 * np.sqrt(hump)
    zeros = np.zeros_like(E0)
    return dict(E0=E0, tf=tf, p1f=zeros, p2f=zeros, p3f=zeros, min_F_N=min_F_N,
                t_min_F_N=zeros, max_friction=zeros + 1.0, t_max_friction=zeros,
                nit=zeros + 3)  # fmt: skip


def synthetic_cases(E0c: float, critical: str) -> list:
    """Records of the solved cases: Table 1's energies and the model's own critical one, keyed
    ``critical`` (the printed paper's row 7) or ``own_critical`` (the corrected paper's); the
    cases above ``E0c`` have a negative least normal reaction."""
    cases = [
        {"case": f"{E0:g}", "E0": E0, "tf": 0.95 * E0**-0.2, "F_N_min": 300.0 - 2.0 * E0}
        for E0 in ENERGIES
    ]
    return cases + [{"case": critical, "E0": E0c, "tf": 0.95 * E0c**-0.2, "F_N_min": 0.0}]


@pytest.fixture
def data():
    sweeps = {m: synthetic_sweep(E0c) for m, E0c in CRITICALS.items()}
    cases = {
        "as_printed": synthetic_cases(CRITICALS["as_printed"], "critical"),
        "consistent": synthetic_cases(CRITICALS["consistent"], "own_critical"),
    }
    return sweeps, dict(CRITICALS), cases


@pytest.fixture
def drawn(monkeypatch):
    """The figures :func:`plotting.save` is given (they are saved as well)."""
    figures = []
    save = plotting.save

    def keep(fig, pdf, png):
        figures.append(fig)
        save(fig, pdf, png)

    monkeypatch.setattr(plotting, "save", keep)
    return figures


@pytest.mark.slow
def test_same_data_same_bytes(data, tmp_path):
    made = []
    for run in ("a", "b"):
        pdf, png = tmp_path / f"{run}.pdf", tmp_path / f"{run}.png"
        draw.printed_vs_corrected(*data, pdf, png)
        made.append((pdf.read_bytes(), png.read_bytes()))
    assert made[0][0][:5] == b"%PDF-" and made[0][1][:8] == b"\x89PNG\r\n\x1a\n"
    assert b"CreationDate" not in made[0][0]
    assert made[0] == made[1]


def test_it_draws_the_curves_criticals_and_cases(data, drawn, tmp_path):
    """... and names a case without its key by its energy."""
    sweeps, criticals, cases = data
    cases["as_printed"] = [{k: v for k, v in c.items() if k != "case"} for c in cases["as_printed"]]
    draw.printed_vs_corrected(sweeps, criticals, cases, tmp_path / "f.pdf", tmp_path / "f.png")
    (fig,) = drawn
    ax_t, ax_n = fig.axes
    for model, sweep in sweeps.items():
        order = np.argsort(sweep["E0"])
        curves = [ln for ln in ax_t.lines if len(ln.get_xdata()) == len(sweep["E0"])]
        assert any(np.array_equal(ln.get_ydata(), sweep["tf"][order]) for ln in curves)
        diamonds = [ln for ln in ax_n.lines if ln.get_marker() == "D"]
        assert any(ln.get_xdata()[0] == criticals[model] for ln in diamonds)
    hollow = [ln for ln in ax_t.lines if ln.get_marker() == "o" and ln.get_markerfacecolor()]
    hollow = [ln for ln in hollow if ln.get_markerfacecolor() == "white"]
    above = sorted(c["E0"] for m in cases for c in cases[m] if c["E0"] > criticals[m])
    assert sorted(float(ln.get_xdata()[0]) for ln in hollow) == above
    assert above == [150.0, 201.0]  # the consistent model's: 150 J and 201 J lie above 132.8 J
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "$E_0$ = 10 J" in labels and "$E_0$ = 203.3 J" in labels
    # the consistent model's own critical case is its row 7, one entry with the printed one's
    assert "critical: consistent 132.8 J" in labels


@pytest.mark.parametrize(
    ("spoil", "message"),
    [
        (lambda s, c, k: c.pop("consistent"), "criticals has the models"),
        (lambda s, c, k: s["as_printed"].pop("min_F_N"), "column 'min_F_N' missing"),
        (lambda s, c, k: s["consistent"].update(tf=s["consistent"]["tf"][:-1]), "unequal length"),
        (lambda s, c, k: s["consistent"].update(tf=np.full(40, np.nan)), "no finite t_f"),
        (lambda s, c, k: c.update(as_printed=float("nan")), "critical energy of model"),
        (lambda s, c, k: k["consistent"][2].update(F_N_min="n/a"), "F_N_min is 'n/a'"),
        (lambda s, c, k: k["as_printed"][0].pop("tf"), "case 0 of model 'as_printed': tf"),
    ],
)
def test_bad_data_fail_with_a_message(data, tmp_path, spoil, message):
    sweeps, criticals, cases = data
    spoil(sweeps, criticals, cases)
    with pytest.raises(ValueError, match=message):
        draw.printed_vs_corrected(sweeps, criticals, cases, tmp_path / "f.pdf", tmp_path / "f.png")
    assert not (tmp_path / "f.png").exists()
