"""docs/fails.md decides every check that does not PASS: each such check of the recorded run, and
of every reading the book keeps beside it, has a row in its decisions table naming the decision
and the robustness of the verdict."""
import re
from pathlib import Path

from workflow.lib import book

ROOT = Path(__file__).resolve().parent.parent
DECISIONS = "## Decisions"


def _decision_rows(text):
    """{check id: row text} of the table under '## Decisions' (a row may name several checks)."""
    part = text[text.index(DECISIONS):]
    part = part[:part.index("\n## ", len(DECISIONS))] if "\n## " in part[len(DECISIONS):] else part
    rows = {}
    for line in part.splitlines():
        if line.startswith("| `"):
            first = line.split(" | ")[0]
            for i in re.findall(r"`([a-z0-9_]+)`", first):
                rows[i] = line
    return rows


def test_every_check_that_does_not_pass_is_decided_with_its_robustness():
    n = book.load_numbers(ROOT)
    rows = _decision_rows((ROOT / "docs" / "fails.md").read_text())
    runs = {"literal": n, **(n.get("readings") or {})}
    missing = sorted({f"{r['id']} ({name}: {r['verdict']})" for name, run in runs.items()
                      for r in run["checks"]["rows"] if r["verdict"] != "PASS" and r["id"] not in rows})
    assert not missing, "checks not decided in docs/fails.md: " + ", ".join(missing)
    for i, line in rows.items():
        cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
        assert len(cells) == 4 and all(cells), f"{i}: a row is check | deciding measurement | decision | robustness"
        assert "to be judged" not in line, f"{i}: its robustness is stated, not to be judged"
