"""The results page: captions from the figure scripts, wall times from benchmarks, checks nested."""
from workflow.lib.page import caption, render


def test_page_gathers_figures_runs_and_checks(tmp_path):
    script = tmp_path / "fig09_x.py"
    script.write_text('"""Fig. 9: a caption."""\nprint(1)\n')
    bench = tmp_path / "abc.tsv"
    bench.write_text("s\th:m:s\tmax_rss\n12.5\t0:00:12\t100\n")
    studies = {"reference": {"values": [None], "run_ids": ["abc"], "parameter": None},
               "mu": {"values": [0.2, 1.0], "run_ids": ["abc", "def"], "parameter": {"name": "mu"}}}
    figures = {"09": {"script": str(script), "studies": ["reference"], "runs": ["abc"]}}
    page = render(figures, studies, "# Paper checks\n| a | b |\n", {"abc": str(bench), "def": str(tmp_path / "none")},
                  "smoke", "rev")
    assert caption(script) == "Fig. 9: a caption."
    assert "![Fig. 9](figures/fig09.png)" in page and "Fig. 9: a caption." in page
    assert "| [`abc`](runs/abc/config.json) | reference; mu (mu = 0.2) | 12 s |" in page
    assert "### Paper checks" in page and "\n# Paper checks" not in page
    assert "2 simulations" in page
