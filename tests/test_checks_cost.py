"""paper_checks.cost: each setting's cost at f times its seeds and the claims two of its runs are
expected to judge differently; two settings' runs set side by side."""
import json

import pytest

import synthetic_results as synthetic
from paper_checks import cost
from paper_checks.__main__ import main as check_main
from paper_checks.values import FAIL, INCONCLUSIVE, PASS


def _run(root, cpu_s):
    """A synthetic results tree, judged, with the numbers.json of a main job of cpu_s seconds."""
    synthetic.paper_world(root)
    check_main(["--results", str(root), "--out", str(root / "checks.json"), "--md", str(root / "checks.md")])
    (root / "numbers.json").write_text(json.dumps({
        "source": {"profile": "paper", "config": ["config/paper.yaml"], "revision": "abc1234", "cpu": "test CPU"},
        "main_job": {"simulations": 10, "cpu_s": cpu_s, "kernel_share": 0.8}}))
    return root


def test_expected_difference_of_two_settings_by_hand():
    sure_pass = {PASS: 1.0, INCONCLUSIVE: 0.0, FAIL: 0.0}
    sure_fail = {PASS: 0.0, INCONCLUSIVE: 0.0, FAIL: 1.0}
    coin = {PASS: 0.5, INCONCLUSIVE: 0.0, FAIL: 0.5}
    assert cost.expected_pair_difference({"1": sure_pass}, {"1": sure_pass}) == 0.0
    assert cost.expected_pair_difference({"1": sure_pass}, {"1": sure_fail}) == 1.0
    assert cost.expected_pair_difference({"1": coin, "2": sure_pass}, {"1": coin, "2": sure_pass}) == pytest.approx(0.5)
    # a claim only one setting has is not counted
    assert cost.expected_pair_difference({"1": sure_pass, "3": coin}, {"1": sure_pass}) == 0.0


def test_two_settings_cost_and_agreement(tmp_path):
    a, b = _run(tmp_path / "a", 7200.0), _run(tmp_path / "b", 1440.0)
    out_json, out_md = tmp_path / "cost.json", tmp_path / "cost.md"
    assert cost.main(["--setting", f"paper={a}", "--setting", f"fast={b}", "--factors", "1,4", "--draws", "50",
                      "--json", str(out_json), "--md", str(out_md)]) == 0
    doc = json.loads(out_json.read_text())
    paper, fast = doc["settings"]
    assert (paper["name"], fast["name"]) == ("paper", "fast")
    # cost scales with the seeds: CPU h at x1 and x4, wall on two cores half of it
    assert paper["by_factor"]["1.0"]["cpu_h"] == pytest.approx(2.0)
    assert paper["by_factor"]["4.0"]["cpu_h"] == pytest.approx(8.0)
    assert fast["by_factor"]["4.0"]["wall_h_two_cores"] == pytest.approx(0.8)
    for row in (paper, fast):
        for v in row["by_factor"].values():
            assert 0.0 <= v["claims_all_same_probability"] <= 1.0 and v["claims_expected_to_differ"] >= 0.0
    # the same world twice: no claim judged differently, and as many expected as two runs of one
    (pair,) = doc["pairs"]
    assert pair["claims_differ"] == [] and pair["contradict"] == []
    assert pair["claims_expected_to_differ"] == pytest.approx(paper["by_factor"]["1.0"]["claims_expected_to_differ"])
    assert "paper against fast" in out_md.read_text()
    firm = doc["cheapest_firm"]["paper"]
    assert firm is None or firm["factor"] in (1.0, 4.0)
