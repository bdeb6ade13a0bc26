"""The figures the checks read, drawn as the paper drew them: Fig. 5 with its three μ curves on a
semilog axis, Fig. 7 semilogarithmic and Fig. 15 linear (their tick labels), Fig. 20 on the
checks' bins, Fig. 21 with the tail fitted over its axis."""
import runpy
import sys
from pathlib import Path

import numpy as np
import pytest

import synthetic_results as synthetic

REPO = Path(__file__).resolve().parent.parent
FIGURES = REPO / "figures"


@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    return synthetic.paper_world(tmp_path_factory.mktemp("figures")) / "studies"


def draw(script, studies, names, monkeypatch, tmp_path):
    """Run a figure script as the workflow does and return the matplotlib figure it saves."""
    monkeypatch.syspath_prepend(str(FIGURES))
    import _common
    saved = []
    monkeypatch.setattr(_common, "save", lambda fig, stem: saved.append(fig))
    argv = [script] + [f"--study={n}={studies / (n + '.nc')}" for n in names] + ["--out", str(tmp_path / "fig")]
    monkeypatch.setattr(sys, "argv", argv)
    runpy.run_path(str(FIGURES / script), run_name="__main__")
    assert len(saved) == 1
    return saved[0]


def test_fig07_is_semilogarithmic(studies, monkeypatch, tmp_path):
    fig = draw("fig07_alpha.py", studies, ["alpha"], monkeypatch, tmp_path)
    assert fig.axes[0].get_yscale() == "log"


def test_fig15_is_linear(studies, monkeypatch, tmp_path):
    fig = draw("fig15_phi_profile.py", studies, ["phi"], monkeypatch, tmp_path)
    assert fig.axes[0].get_yscale() == "linear"


def test_fig05_draws_the_papers_three_mu_curves(studies, monkeypatch, tmp_path):
    fig = draw("fig05_mu.py", studies, ["mu"], monkeypatch, tmp_path)
    ax = fig.axes[0]
    assert ax.get_yscale() == "log"
    labels = [line.get_label() for line in ax.get_lines()]
    shown = sorted(float(lab.split("=")[1].split("(")[0]) for lab in labels if lab.startswith("mu ="))
    assert shown == [0.05, 0.2, 1.0]


def test_fig20_reads_the_histograms_on_the_rules_bins(studies, monkeypatch, tmp_path):
    fig = draw("fig20_fabric.py", studies, ["reference", "reversed"], monkeypatch, tmp_path)
    titles = [ax.get_title() for ax in fig.axes]
    assert "30° bins" in titles[0] and "20° bins" in titles[1] and "20° bins" in titles[2]


def test_fig21_fits_the_tail_over_the_papers_axis(studies, monkeypatch, tmp_path):
    from shearcell_analysis.forces import TAIL_WINDOW
    fig = draw("fig21_forces.py", studies, ["reference"], monkeypatch, tmp_path)
    semilog = fig.axes[1]
    assert semilog.get_yscale() == "log" and semilog.get_xlim() == pytest.approx((0.0, TAIL_WINDOW[1]))
    assert any(f"fit on [{TAIL_WINDOW[0]:g}, {TAIL_WINDOW[1]:g}]" in line.get_label() for line in semilog.get_lines())


def test_the_tail_fit_on_a_curved_tail_depends_on_its_window():
    """A tail whose local decay rate falls from 1 near the mean to 0.25 far out (two
    exponentials): the fit near the mean lies inside the paper's 0.6-1.05, the fit over Fig.
    21's axis below it. The window decides the verdict, which is why the checks report both."""
    from shearcell_analysis.forces import tail_fit_log_bins
    x = np.logspace(-2, np.log10(20), 40)
    p = 0.9 * np.exp(-1.0 * x) + 1e-2 * np.exp(-0.25 * x)
    near, *_ = tail_fit_log_bins(x, p, 1.0, 3.0)
    far, *_ = tail_fit_log_bins(x, p, 1.0, 20.0)
    sel = (x >= 1.0) & (x <= 20.0)
    assert far == pytest.approx(-np.polyfit(x[sel], np.log(p[sel]), 1)[0])
    assert 0.6 < near < 1.05 and far < 0.6


# The study each figure of claims.yaml's `figures` table draws (a new entry must be added here).
DRAWN_FROM = {"5": "mu", "6": "e_n", "7": "alpha", "8": "mu_bottom", "12": "reference", "15": "phi"}


@pytest.mark.parametrize("key", sorted(DRAWN_FROM, key=int))
def test_every_figure_of_the_table_is_drawn_on_the_papers_scale(key, studies, monkeypatch, tmp_path):
    import yaml
    table = yaml.safe_load((REPO / "paper_checks" / "claims.yaml").read_text(encoding="utf-8"))["figures"]
    assert set(DRAWN_FROM) == {k for k in table if k.isdigit()}
    script = next(FIGURES.glob(f"fig{int(key):02d}_*.py")).name
    fig = draw(script, studies, [DRAWN_FROM[key]], monkeypatch, tmp_path)
    assert fig.axes[0].get_yscale() == {"semilog": "log", "linear": "linear"}[table[key]["scale"]]
