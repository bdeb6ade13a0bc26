"""The book keeps another reading's run beside the literal one (workflow/lib/book.py
publish-reading): its numbers as docs/data/readings/NAME.json, its comparison figures as
docs/gallery/<name>/, the side-by-side table and figures of docs/jammed.md, and each reading's
claim count in the README's headline."""
import copy
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from workflow.lib import book, book_blocks

ROOT = Path(__file__).resolve().parent.parent
PAGE = """# Two readings

<!-- generated: readings-side-by-side -->
<!-- /generated: readings-side-by-side -->

<!-- generated: readings-figures -->
<!-- /generated: readings-figures -->

<!-- generated: not-passing -->
<!-- /generated: not-passing -->
"""


def _tree(tmp_path):
    """A book with the recorded literal run, a README headline and a page of both blocks."""
    (tmp_path / "docs" / "data").mkdir(parents=True)
    (tmp_path / "docs" / "gallery").mkdir()
    shutil.copy(ROOT / book.NUMBERS, tmp_path / book.NUMBERS)
    (tmp_path / "README.md").write_text("<!-- generated: headline -->\n<!-- /generated: headline -->\n")
    (tmp_path / "docs" / "jammed.md").write_text(PAGE)
    return json.loads((ROOT / book.NUMBERS).read_text())


def _run(tmp_path, numbers, big=()):
    """A results tree of another reading: its numbers.json and the comparison figures (those in
    `big` as PNGs over the gallery's limit)."""
    res = tmp_path / "J" / "results"
    (res / "figures").mkdir(parents=True)
    rng = np.random.default_rng(1)
    for n in book.READING_FIGURES:
        side = 320 if n in big else 20
        img = rng.integers(0, 256, (side, side, 3), dtype=np.uint8).repeat(3, 0).repeat(3, 1)
        Image.fromarray(img).save(res / "figures" / f"fig{n}.png")
    (res / "numbers.json").write_text(json.dumps(numbers))
    return res / "numbers.json"


def _flip(numbers, check_id, verdict, ours):
    """numbers with one check's verdict and value changed, and the claims counted again."""
    out = copy.deepcopy(numbers)
    row = next(r for r in out["checks"]["rows"] if r["id"] == check_id)
    row.update(verdict=verdict, ours=ours)
    out["source"]["revision"] = "abcdef0123456789"
    return out, row["claim"]


def test_a_reading_is_kept_beside_the_literal_one_and_every_changed_check_is_listed(tmp_path):
    literal = _tree(tmp_path)
    passing = next(r for r in literal["checks"]["rows"] if r["verdict"] == "PASS")
    jammed, claim = _flip(literal, passing["id"], "FAIL", "9.99 ± 0.01")
    src = _run(tmp_path, jammed, big=("19",))
    assert (src.parent / "figures" / "fig19.png").stat().st_size > book.GALLERY_LIMIT  # stored quantised
    book.publish_reading("jammed", src, root=tmp_path)

    kept = json.loads((tmp_path / book.READINGS / "jammed.json").read_text())
    assert kept["checks"]["rows"] == jammed["checks"]["rows"] and kept["gallery"]["figures"] == list(book.READING_FIGURES)
    for n in book.READING_FIGURES:
        f = tmp_path / "docs" / "gallery" / "jammed" / f"fig{n}.png"
        assert f.exists() and f.stat().st_size <= book.GALLERY_LIMIT
    page = (tmp_path / "docs" / "jammed.md").read_text()
    assert "**1 checks change verdict between the readings**" in page
    assert f"- `{passing['id']}` (claim {claim};" in page and "jammed **FAIL** at 9.99 ± 0.01" in page
    assert "| check | claim | literal: verdict (seeds) |" in page and "jammed: robustness |" in page
    assert "![Fig. 19, jammed](gallery/jammed/fig19.png)" in page and "![Fig. 19, literal](gallery/fig19.png)" in page
    # docs/fails.md's table: a check that fails in one reading only is listed, with both
    fails = page[page.index("<!-- generated: not-passing -->"):]
    assert "The jammed reading's run (" in fails and "| check | claim | literal: verdict (seeds) |" in fails
    line = next(ln for ln in fails.splitlines() if ln.startswith(f"| `{passing['id']}` |"))
    assert "**PASS**" in line and "**FAIL**" in line and "9.99 ± 0.01" in line
    readme = (tmp_path / "README.md").read_text()
    assert "**Claims, the literal reading:**" in readme and "**Claims, the jammed reading** (abcdef0" in readme
    # the book is consistent with what it keeps, and cites a reading's numbers by key
    assert book.stale_pages(tmp_path) == {}
    n = book.load_numbers(tmp_path)
    assert book.lookup(n, "readings.jammed.checks.claims.total") == literal["checks"]["claims"]["total"]


def test_without_another_reading_the_blocks_say_so():
    n = json.loads((ROOT / book.NUMBERS).read_text())
    assert "keeps no reading besides the literal one" in book_blocks.readings_side_by_side(n)
    assert "keeps no figure of another reading" in book_blocks.readings_figures(n)
    assert "literal reading" not in book_blocks.headline(n)


def test_a_reading_needs_a_name_that_is_not_the_literal_one(tmp_path):
    literal = _tree(tmp_path)
    with pytest.raises(book.BookError, match="not 'literal'"):
        book.publish_reading("literal", _run(tmp_path, literal), root=tmp_path)
    with pytest.raises(book.BookError, match="lower-case"):
        book.publish_reading("../x", _run(tmp_path / "b", literal), root=tmp_path)


def test_every_committed_figure_is_within_the_gallery_limit():
    for f in sorted((ROOT / "docs" / "gallery").rglob("*.png")):
        assert f.stat().st_size <= book.GALLERY_LIMIT, f


def test_the_comparison_in_the_docs_is_what_compare_makes_of_the_kept_readings(monkeypatch):
    """docs/data/compare_literal_jammed.md is paper_checks.compare's output on the two numbers
    files the book keeps (docs/jammed.md gives the command)."""
    from paper_checks import compare

    kept = ROOT / book.READINGS / "jammed.json"
    if not kept.exists():
        pytest.skip("the book keeps no jammed reading")
    monkeypatch.chdir(ROOT)
    lines = compare.compare(book.NUMBERS, f"{book.READINGS}/jammed.json", ("literal", "jammed"))[0]
    assert (ROOT / "docs" / "data" / "compare_literal_jammed.md").read_text() == "\n".join(lines) + "\n"
