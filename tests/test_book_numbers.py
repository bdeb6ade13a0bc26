"""The book's generated parts agree with docs/data/numbers.json (workflow/lib/book.py): the
generated page and blocks are up to date, and every cited number is its value there."""
import json

import pytest

from workflow.lib import book


def test_generated_pages_are_up_to_date():
    stale = book.stale_pages()
    assert not stale, "\n".join(
        f"{name}:{line}: is {have!r}, docs/data/numbers.json makes {want!r}" for name, (line, have, want) in stale.items()
    ) + "\n(/usr/bin/python3 -m workflow.lib.book regenerate)"


def test_cited_numbers_agree_with_the_numbers_they_name():
    bad = book.disagreeing_numbers()
    assert not bad, "\n".join(f"{p}:{line}: {text!r} cites {key}, which is {want!r}" for p, line, text, key, want in bad)


def test_the_book_cites_numbers_at_all():
    """A mechanism nothing uses checks nothing: the README's headline is generated, and the
    pages cite numbers by key."""
    text = (book.ROOT / "README.md").read_text()
    assert "<!-- generated: headline -->" in text
    assert sum(len(book.CITED.findall(p.read_text())) for p in book.pages()) >= 3


def _tree(tmp_path, numbers, page):
    (tmp_path / "docs" / "data").mkdir(parents=True)
    (tmp_path / "docs" / "data" / "numbers.json").write_text(json.dumps(numbers))
    (tmp_path / "README.md").write_text(page)
    for name, fn in book.GENERATED_FILES.items():
        (tmp_path / name).write_text(fn(numbers))
    return tmp_path


def test_a_cited_number_typed_by_hand_is_caught(tmp_path, numbers=None):
    numbers = book.load_numbers()
    n = numbers["checks"]["verdicts"]["PASS"]
    root = _tree(tmp_path, numbers, f'PASS: [{n}](docs/results.md "n: checks.verdicts.PASS").\n')
    assert book.disagreeing_numbers(root) == []
    (root / "README.md").write_text(f'PASS: [{n + 1}](docs/results.md "n: checks.verdicts.PASS").\n')
    assert book.disagreeing_numbers(root) == [("README.md", 1, str(n + 1), "checks.verdicts.PASS", str(n))]
    (root / "README.md").write_text('[1](x "n: checks.no_such_key")\n')
    with pytest.raises(book.BookError, match="no_such_key"):
        book.disagreeing_numbers(root)


def test_a_stale_block_or_page_is_caught(tmp_path):
    numbers = book.load_numbers()
    page = "# x\n<!-- generated: headline -->\n<!-- /generated: headline -->\n"
    root = _tree(tmp_path, numbers, page)
    assert list(book.stale_pages(root)) == ["README.md"]
    book.regenerate(root)
    assert book.stale_pages(root) == {}
    numbers["checks"]["verdicts"]["PASS"] += 1
    (root / "docs" / "data" / "numbers.json").write_text(json.dumps(numbers))
    assert sorted(book.stale_pages(root)) == ["README.md", "docs/results.md"]


def test_formats():
    assert book.formatted(3) == "3" and book.formatted(0.123456) == "0.123" and book.formatted(0.9258, ".0%") == "93%"
    assert book.formatted(6163.0, ".0f") == "6163" and book.formatted(None) == "—"
