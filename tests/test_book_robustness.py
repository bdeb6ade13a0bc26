"""The book carries the robustness the checker judged: numbers.json's rows their robustness
column, the claims line the count reproduced robustly beside the default count."""
from workflow.lib import book_blocks, numbers


def _doc(robust):
    rec = {"id": "a_check", "claim": 2, "verdict": "PASS", "ours": "1.0 ± 0.1", "reason": ""}
    other = {"id": "b_check", "claim": 3, "verdict": "PASS", "ours": "2.0 ± 0.1", "reason": ""}
    if robust is not None:
        rec.update(alternatives=[{"freedom": "band", "label": "r <= 18", "verdict": "FAIL", "ours": "", "reason": ""}],
                   robust=False, flipped_by=["r <= 18 → FAIL"], not_run=[])
        other.update(alternatives=[], robust=True, flipped_by=[], not_run=[])
    claims = [{"claim": 2, "status": "reproduced", "robust": None if robust is None else False},
              {"claim": 3, "status": "reproduced", "robust": None if robust is None else True}]
    return {"summary": {"total": 2, "PASS": 2}, "claim_summary": claims, "claims": [rec, other]}


def test_robust_count_and_column_when_judged():
    c = numbers.checks_numbers(_doc(robust=True))
    assert c["claims"]["reproduced"] == 2 and c["claims"]["robust"] == 1
    line = book_blocks.claims_line(c)
    assert line.startswith("2 of 2 claims reproduced") and "1 of them reproduced robustly" in line
    table = book_blocks._checks_table(c)
    assert "robustness" in table[0]
    assert "r <= 18" in table[2] and "FAIL" in table[2]


def test_without_alternatives_the_book_says_nothing_of_robustness():
    c = numbers.checks_numbers(_doc(robust=None))
    assert "robust" not in c["claims"]
    assert "robustly" not in book_blocks.claims_line(c)
    assert "robustness" not in book_blocks._checks_table(c)[0]


def test_fails_page_lists_every_check_that_does_not_pass_with_its_robustness():
    doc = _doc(robust=True)
    doc["claims"][1].update(verdict="FAIL")
    doc["claim_summary"][1].update(status="not reproduced", robust=False)
    n = {"checks": numbers.checks_numbers(doc), "source": {"profile": "paper", "revision": "abc1234"}}
    text = book_blocks.not_passing(n)
    assert "`b_check`" in text and "**FAIL**" in text
    assert "`a_check`" not in text  # it PASSes
