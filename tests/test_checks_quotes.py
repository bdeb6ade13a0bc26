"""paper_checks.quotes on a synthetic paper: an OCR-like copy (two columns read across, words
run together, hyphenation, μ read as u, minus signs dropped, letters misread) must still show
every genuine quote, and must not show an outside source's words, a paraphrase or a changed
number as the paper's."""
import random
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

from paper_checks import quotes

REPO = Path(__file__).resolve().parent.parent

LEFT = ("Figure 5 shows that a higher friction coefficient μ leads to a larger tangential velocity in "
        "the shearing zone but to smaller velocities outside. The width of the shear zone is not "
        "influenced much by μ, i.e., the curves in Fig. 5 cross at r = 6. Note that even with very low "
        "Coulomb friction (μ = 0.05) a considerable shearing of the granulate takes place mostly due "
        "to the rough surface of the inner ring.")
RIGHT = ("The distribution shows a distinct tail for high forces that can be fitted by an exponential "
         "function with an exponent between −0.6 f/<f> and −1.05 f/<f>. The distribution becomes very "
         "noisy for small forces due to logarithmic binning and no clear statement is possible there. "
         "In some small areas, the initial triangular lattice remains frozen.")

GENUINE = [
    "Figure 5 shows that a higher friction coefficient μ leads to a larger tangential velocity in the shearing zone",
    "the curves in Fig. 5 cross at r = 6",
    "Note that even with very low Coulomb friction (μ = 0.05) a considerable shearing of the granulate takes place",
    "an exponential function with an exponent between −0.6 f/<f> and −1.05 f/<f>",
    # two fragments, the second one after an elision
    "The distribution becomes very noisy for small forces … no clear statement is possible there.",
]


def ocr(left, right, seed=3, width=38):
    """The two columns read line by line across, as a two-column scan's OCR reads them, with
    the noise such a scan has."""
    rng = random.Random(seed)
    a, b = textwrap.wrap(left, width), textwrap.wrap(right, width)
    lines = []
    for i in range(max(len(a), len(b))):
        line = (a[i] if i < len(a) else "") + "  " + (b[i] if i < len(b) else "")
        lines.append(line)
    text = "\n".join(lines)
    text = text.replace("μ", "u").replace("−", "")
    out = []
    for ch in text:
        r = rng.random()
        if ch == " " and r < 0.3:
            continue                                   # words run together
        if ch.isalpha() and r < 0.02:
            out.append({"l": "1", "e": "c", "n": "fi", "o": "0"}.get(ch, ch.upper()))
            continue
        out.append(ch)
    text = "".join(out)
    return text.replace("velocity", "veloc-\nity", 1)   # a hyphenated line end


@pytest.fixture(scope="module")
def text():
    return quotes.normalise(ocr(LEFT, RIGHT))


def test_genuine_quotes_are_found_through_the_noise(text):
    for q in GENUINE:
        status, parts = quotes.check_quote(q, text)
        assert status == quotes.FOUND, (q, parts)


def test_a_sentence_broken_by_the_other_column_is_found(text):
    """The first sentence of the left column spans several OCR lines, each followed by a line
    of the right column."""
    q = LEFT.split(". ")[0]
    assert quotes.check_quote(q, text)[0] == quotes.FOUND


def test_a_sentence_whose_end_the_ocr_put_before_its_start_is_found():
    """Across a page, a two-column OCR can read a sentence's end (top of the next column) before
    its start: both runs of its words are found, in two pieces."""
    start, end = "A steep decrease within the shear zone can be found", "whereas the decrease more outside is much slower."
    page = quotes.normalise(f"{end} {RIGHT} {LEFT} {start} and then another line of text.")
    status, parts = quotes.check_quote(f"{start} {end}", page)
    assert status == quotes.FOUND and parts[0][1].pieces == 2


def test_an_outside_source_a_paraphrase_and_a_changed_number_are_not_the_papers(text):
    outside = "Howell, Behringer and Veje: a continuous transition at packing fraction 0.776"
    assert quotes.check_quote(outside, text)[0] == quotes.NOT_FOUND
    paraphrase = "More friction speeds up the shear zone and slows the packing outside it"
    assert quotes.check_quote(paraphrase, text)[0] == quotes.NOT_FOUND
    changed = "the curves in Fig. 5 cross at r = 8"
    status, parts = quotes.check_quote(changed, text)
    assert status == quotes.NUMBERS_DIFFER and "8" in parts[0][1].missing_numbers


def test_the_command_line_checks_a_claims_file_and_fails_on_an_unfound_quote(tmp_path):
    paper = tmp_path / "paper.txt"
    paper.write_text(ocr(LEFT, RIGHT), encoding="utf-8")
    doc = yaml.safe_load((REPO / "paper_checks" / "claims.yaml").read_text(encoding="utf-8"))
    mu = next(c for c in doc["claims"] if c["id"] == "mu_profiles_cross")
    mu["freedoms"] = [{"name": "tolerance", "kind": "bound", "fixed_by": "the curves in Fig. 5 cross at r = 6"}]
    doc["claims"] = [mu]
    doc["rules"] = {}
    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump(doc, allow_unicode=True), encoding="utf-8")
    from paper_checks import experiment_data as experiment
    rows = tmp_path / "experiment.csv"
    rows.write_text(",".join(experiment.COLUMNS) + "\n", encoding="utf-8")
    run = lambda claims: subprocess.run([sys.executable, "-m", "paper_checks.quotes", str(paper),
                                         "--claims", str(claims), "--experiment", str(rows)],
                                        cwd=REPO, capture_output=True, text=True)
    ok = run(good)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    assert "| claims.yaml mu_profiles_cross | found" in ok.stdout
    mu["paper"] = "Howell, Behringer and Veje: a continuous transition at packing fraction 0.776"
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(doc, allow_unicode=True), encoding="utf-8")
    out = run(bad)
    assert out.returncode == 1 and "not found" in out.stdout


def test_every_text_the_project_attributes_to_the_paper_is_collected():
    from paper_checks import claims, experiment_data as experiment
    items = quotes.quotes_of(claims.load(), experiment.load())
    where = {w for w, _ in items}
    assert "claims.yaml fabric_shear_zone_into_rotation" in where
    assert "claims.yaml fabric_shear_zone_into_rotation / sign" in where        # a fixed_by quote
    assert "claims.yaml rules.shear_zone" in where
    assert "data/experiment.csv vt_pdf_peak_r1_moving" in where
    assert "claims.yaml exp_transition_phi" not in where                       # an outside source
