"""The checker end to end on synthetic results/ trees laid out as docs/data-format.md says."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

import synthetic_results as synthetic

REPO = Path(__file__).resolve().parent.parent


def check(root):
    out, md = root / "checks.json", root / "checks.md"
    subprocess.run([sys.executable, "-m", "paper_checks", "--results", str(root),
                    "--out", str(out), "--md", str(md)], check=True, cwd=REPO,
                   capture_output=True, text=True)
    doc = json.loads(out.read_text())
    return {c["id"]: c for c in doc["claims"]}, doc, md.read_text()


@pytest.fixture(scope="module")
def paper_like(tmp_path_factory):
    return check(synthetic.paper_world(tmp_path_factory.mktemp("paper")))


def test_writes_both_files(paper_like):
    by_id, doc, md = paper_like
    assert doc["schema"] == "shearcell-paper-checks/3"
    assert doc["summary"]["total"] == len(by_id)
    assert md.startswith("# Paper checks")
    for cid in by_id:
        assert f"| {cid} |" in md
    for c in by_id.values():
        assert c["verdict"] in {"PASS", "FAIL", "INCONCLUSIVE", "NOT COMPUTABLE"}


def test_paper_like_world_passes_what_it_was_built_to_pass(paper_like):
    by_id, _, _ = paper_like
    expected_pass = ["table2_contact_time", "table2_restitution", "bottom_friction_stop_analytic",
                     "mu_profiles_cross", "spin_sign_oscillation", "phi_r_period_shear_zone",
                     "fabric_shear_zone_peaks", "phi_r_layering_shear_zone", "force_tail_exponent_fit", "outer_solid_block",
                     "steady_reference_shear_zone", "phi_0834_blocked", "phi_0784_no_shear"]
    for cid in expected_pass:
        assert by_id[cid]["verdict"] == "PASS", (cid, by_id[cid])
    # no claim broke on a well-formed input; the base study's one revolution after the first
    # cannot show a steady state, by the rule
    internal = [c for c in by_id.values() if c["verdict"] == "NOT COMPUTABLE"
                and not c["id"].startswith("exp_fig") and c["id"] != "steady_base_far_field"]
    assert internal == []
    assert "whole revolutions" in by_id["steady_base_far_field"]["reason"]


def kernel_derived():
    """The kernel's own derived values for Table II (`shearcell validate`), None if unbuilt."""
    kernel = REPO / "build" / "bin" / "shearcell"
    if not kernel.exists():
        return None
    out = subprocess.run([str(kernel), "validate", str(REPO / "examples" / "couette.json")],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)["derived"]


def test_the_collision_restitution_fails_as_the_paper_warns(tmp_path):
    """Table II's e_n = 0.3 is the small-eta formula; a head-on collision under the paper's law
    rebounds with 0.48. The world's derived values are the kernel's own when it is built and
    otherwise the closed-form collision (tests/synthetic_results.head_on), which agree; a world
    whose collision did follow the formula passes, so the verdict follows the number."""
    computed = synthetic.derived()["pairs"]["small-small"]
    assert computed["e_n"] == pytest.approx(0.282, abs=1e-3) and computed["e_n_exact"] == pytest.approx(0.479, abs=1e-3)
    kernel = kernel_derived()
    if kernel is not None:
        for key in ("t_c", "e_n", "t_c_exact", "e_n_exact"):
            assert kernel["pairs"]["small-small"][key] == pytest.approx(computed[key], rel=1e-6), key
    world = kernel if kernel is not None else synthetic.derived()
    by_id, _, _ = check(synthetic.paper_world(tmp_path / "law", derived_values=world))
    assert by_id["table2_restitution_collision"]["verdict"] == "FAIL"
    assert by_id["table2_restitution_collision"]["value"] == pytest.approx(0.479, abs=1e-3)
    assert by_id["table2_restitution"]["verdict"] == "PASS"          # the formula's 0.28
    small_eta = synthetic.derived()
    small_eta["pairs"]["small-small"]["e_n_exact"] = small_eta["pairs"]["small-small"]["e_n"]
    by_id, _, _ = check(synthetic.paper_world(tmp_path / "formula", derived_values=small_eta))
    assert by_id["table2_restitution_collision"]["verdict"] == "PASS"


def test_undigitised_experiment_is_not_computable_with_reason(paper_like):
    by_id, _, md = paper_like
    c = by_id["exp_fig4_vt_profile"]
    assert c["verdict"] == "NOT COMPUTABLE" and "digitised" in c["reason"]
    assert "NOT COMPUTABLE" in md


def test_broken_features_fail_their_claims(tmp_path):
    by_id, _, _ = check(synthetic.paper_world(tmp_path, spin_amp=0.0, layered=False, drift=0.05))
    assert by_id["spin_sign_oscillation"]["verdict"] == "FAIL"
    assert by_id["steady_reference_shear_zone"]["verdict"] == "FAIL"
    assert by_id["phi_r_layering_shear_zone"]["verdict"] == "FAIL"
    assert by_id["phi_r_layering_outer_wall"]["verdict"] == "FAIL"
    assert by_id["spin_amplitude_decreasing"]["verdict"] == "NOT COMPUTABLE"  # no lobes at all


def test_missing_inputs_are_not_computable(tmp_path):
    by_id, doc, _ = check(synthetic.paper_world(tmp_path, missing=("mu", "phi"), stop_run=False))
    for cid in ("mu_profiles_cross", "mu_shear_zone_order", "phi_0834_blocked", "exp_transition_phi",
                "bottom_friction_stop_paper"):
        assert by_id[cid]["verdict"] == "NOT COMPUTABLE", cid
        assert "missing input" in by_id[cid]["reason"]
    assert by_id["table2_contact_time"]["verdict"] == "PASS"


def test_empty_results_dir_still_writes_both_files(tmp_path):
    by_id, doc, md = check(tmp_path)
    assert doc["summary"]["NOT COMPUTABLE"] == doc["summary"]["total"]
    assert "NOT COMPUTABLE" in md
