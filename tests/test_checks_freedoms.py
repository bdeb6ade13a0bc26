"""Every check's degrees of freedom (claims.yaml `freedoms`, `rules`, `figures`): declared,
consistent with what the check does, one rule wherever the same words recur, comparison sets
as the paper's sentences and figures make them, and a project that refers to nothing outside
itself."""
import copy
import re
from pathlib import Path

import pytest

from paper_checks import claims, docs, freedoms

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def doc():
    return claims.load()


def by_id(doc, cid):
    return next(c for c in doc["claims"] if c["id"] == cid)


def test_every_check_lists_its_freedoms_and_every_chosen_one_has_a_rule(doc):
    for c in doc["claims"]:
        assert c["freedoms"], c["id"]
        for fr in c["freedoms"]:
            if "rule" in fr:
                assert fr["rule"] in doc["rules"], (c["id"], fr["name"])
                assert freedoms.alternatives(fr, doc["rules"]) or fr.get("no_alternative"), (c["id"], fr["name"])
            else:
                assert fr.get("fixed_by") or fr.get("fixed_by_figure"), (c["id"], fr["name"])
    assert freedoms.problems(doc) == []


def test_every_rule_fixes_some_check(doc):
    used = {fr["rule"] for c in doc["claims"] for fr in c["freedoms"] if "rule" in fr}
    assert set(doc["rules"]) == used


def test_a_default_that_is_not_what_the_check_does_is_refused(doc):
    d = copy.deepcopy(doc)
    c = by_id(d, "mu_outside_order")
    c["quantity"]["args"]["r_range"] = [8.0, 14.0]          # the band moved, the freedom not
    assert any("mu_outside_order / band" in p and "default" in p for p in freedoms.problems(d))
    d = copy.deepcopy(doc)
    fr = by_id(d, "mu_outside_order")["freedoms"][0]
    fr["default"] = fr["alternatives"] = None
    del fr["default"], fr["alternatives"]
    fr["rule"] = "nowhere"
    assert any("unknown rule" in p for p in freedoms.problems(d))
    d = copy.deepcopy(doc)
    fr = next(f for f in by_id(d, "rms_comparable_in_shear_zone")["freedoms"] if f["name"] == "comparable")
    del fr["reason"]
    assert any("without a reason" in p for p in freedoms.problems(d))


def test_the_same_words_get_the_same_rule(doc):
    """A band ruled by shear_zone ends where the rule's does (a check may start later, with its
    reason), one ruled by outer_region or first_layer is the rule's band, and every threshold of
    'shears' and bound of 'unchanged' is the rule's number."""
    rules = doc["rules"]
    for c in doc["claims"]:
        for fr in c["freedoms"]:
            rule = rules.get(fr.get("rule"), {})
            if "default" not in rule or "default" not in fr:
                continue
            if rule["kind"] == "band" and fr["kind"] == "band" and isinstance(fr["default"], list):
                assert fr["default"][1] == rule["default"][1], (c["id"], fr["name"])
                if fr["default"] != rule["default"]:
                    assert fr.get("reason"), (c["id"], fr["name"])
            elif fr["rule"] in ("shears", "unchanged"):
                assert fr["default"] == rule["default"], (c["id"], fr["name"])
    # the phrases the rules name recur in the checks that use them
    users = {fr["rule"] for c in doc["claims"] for fr in c["freedoms"] if "rule" in fr}
    for name in ("shear_zone", "outer_region", "first_layer", "shears", "unchanged", "comparable", "homogeneous"):
        assert name in users, name


def test_a_claim_tested_on_a_figure_uses_that_figures_curves(doc):
    """A study read across its values, for a figure of `figures` that names its curves, reads
    exactly those curves (Fig. 5: μ = 1, 0.2, 0.05; not the study's four), unless a sentence
    names a pair of them."""
    series = {"vt_study_series", "vt_study_spread", "vt_study_max_difference", "vt_study_max_log_ratio"}
    for c in doc["claims"]:
        q = c["quantity"]
        fig = doc["figures"].get(c["figure"])
        if q["name"] not in series or not fig or fig.get("curves") is None:
            continue
        values = q["args"].get("values")
        assert values is not None, f"{c['id']} reads every value of {q['args']['study']}, not Fig. {c['figure']}'s curves"
        assert set(values) <= set(fig["curves"]), c["id"]
        if set(values) != set(fig["curves"]):
            named = next(fr for fr in c["freedoms"] if fr["kind"] == "comparison")
            assert "fixed_by" in named, c["id"]      # the sentence names the pair
    assert by_id(doc, "mu_outside_order")["quantity"]["args"]["values"] == [0.05, 0.2, 1.0]


def test_fabric_middle_homogeneous_compares_with_the_shear_zone_only(doc):
    c = by_id(doc, "fabric_middle_homogeneous")
    assert c["quantity"]["args"]["against"] == [0]
    fr = next(f for f in c["freedoms"] if f["name"] == "against")
    assert "outside the shear zone" in fr["fixed_by"]


def test_the_fabric_note_quotes_the_sentence_that_settles_the_rotation_sign(doc):
    c = by_id(doc, "fabric_shear_zone_into_rotation")
    assert "whereas in Fig. 20(a) we measured the opposite" in c["paper"]
    assert "paradox" not in c["note"].lower() and "ambiguous" not in c["note"].lower()
    assert c["quantity"]["args"]["relative_to"] == "rotation"


def test_the_force_tail_window_is_the_one_the_figure_draws(doc):
    from shearcell_analysis.forces import TAIL_WINDOW
    c = by_id(doc, "force_tail_exponent_fit")
    args = c["quantity"]["args"]
    assert (args["x_min"], args["x_max"]) == TAIL_WINDOW
    labels = [a.label for a in freedoms.all_alternatives(c, doc["rules"])]
    for window in ("[1, 3]", "[1, 5]", "[2, 8]"):
        assert any(window in lab for lab in labels), window
    assert any("maximum likelihood" in lab for lab in labels)


def test_checks_reading_a_figure_as_drawn_use_the_papers_scale(doc):
    assert doc["figures"]["7"]["scale"] == "semilog" and doc["figures"]["15"]["scale"] == "linear"
    assert doc["figures"]["12"]["scale"] == "linear"
    assert by_id(doc, "rms_steep_then_slow")["quantity"]["args"]["scale"] == "linear"
    assert by_id(doc, "alpha_profile_max_difference")["quantity"]["name"] == "vt_study_max_log_ratio"


def test_no_quote_of_the_paper_cites_another_work(doc):
    """`paper:` holds the paper's own words; an outside source goes under `outside:`."""
    cite = re.compile(r"et al|Phys\. Rev|PRL|Lett\.|\(\d{4}\)|Howell|Behringer|Veje")
    for c in doc["claims"]:
        assert not cite.search(c.get("paper", "")), c["id"]
        assert ("paper" in c) != ("outside" in c), c["id"]
    assert by_id(doc, "exp_transition_phi")["outside"]["source"].startswith("D. Howell")


def test_docs_checks_md_is_generated_from_claims_yaml(doc):
    page = (REPO / "docs" / "checks.md").read_text(encoding="utf-8")
    assert page == docs.page(doc), "docs/checks.md is stale: python3 -m paper_checks.docs"


# That paper_checks, like the rest of the tree, names nothing outside the repository, no path
# that does not exist and no history: tests/test_book_standalone.py.
