"""The project speaks of itself as it is and stands alone (tests/book_scan.py): no word about how
it was developed, every repository path a doc or a comment names exists, and nothing refers to a
file outside the repository. Files other branches own and still have to clean are listed in
book_scan's *_KNOWN tables with what they hold; a file cleaned must leave its table."""
import book_scan as scan

SELF = {"tests/book_scan.py", "tests/test_book_standalone.py"}


def _files():
    return [f for f in scan.tracked_text_files() if f not in SELF]


def _check(found, known, what):
    new = {f: hits for f, hits in found.items() if f not in known}
    changed = {f: (known[f], len(found.get(f, []))) for f in known if len(found.get(f, [])) != known[f]}
    lines = [f"{f}:{i}: {text}" for f, hits in sorted(new.items()) for i, text in hits]
    lines += [f"{f}: book_scan lists {k} {what}, it has {n} now: update its entry" for f, (k, n) in changed.items()]
    assert not lines, f"{what}:\n" + "\n".join(lines)


def test_no_word_about_how_the_project_was_developed():
    found = {f: scan.matches(scan.HISTORY, f) for f in _files()}
    _check({f: h for f, h in found.items() if h}, scan.HISTORY_KNOWN, "lines about the project's history")


def test_every_repository_path_named_exists():
    found = {f: [(i, t) for i, t in scan.missing_paths(f)] for f in _files()}
    _check({f: h for f, h in found.items() if h}, scan.PATHS_KNOWN, "paths that do not exist")


def test_nothing_refers_outside_the_repository():
    found = {f: scan.matches(scan.OUTSIDE, f) for f in _files()}
    _check({f: h for f, h in found.items() if h}, scan.OUTSIDE_KNOWN, "references outside the repository")


def test_the_scan_sees_what_it_looks_for(tmp_path, monkeypatch):
    """The outside patterns catch a reference of their kind, and no pattern flags a plain sentence
    (the history patterns are held to the tree itself by the test above)."""
    for bad in ("see shared/" + "paper/DIGEST.md", "../" + "shared/DESIGN.md"):
        assert any(p.search(bad) for p in scan.OUTSIDE), bad
    for good in ("the run is resumed from its checkpoint", "results/#anchor", "seeds 1–4 and 101–104"):
        assert not any(p.search(good) for p in scan.HISTORY + scan.OUTSIDE), good
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "a.md").write_text("see docs/a.md and docs/b.md and workflow/rules/*.smk\n")
    monkeypatch.setattr(scan, "ROOT", tmp_path)
    monkeypatch.setattr(scan, "checkout", lambda: (("docs/a.md",), frozenset({"docs/a.md", "docs"})))
    assert scan.missing_paths("docs/a.md") == [(1, "docs/b.md"), (1, "workflow/rules/*.smk")]


def test_the_readme_indexes_every_page_of_the_book():
    """README.md's "The book" has one row per page of docs/, and a page it names exists or is
    one another branch adds (book_scan.PATHS_KNOWN)."""
    text = (scan.ROOT / "README.md").read_text()
    book = text[text.index("## The book"):]
    rows = set(scan.re.findall(r"^\| \[docs/([\w.-]+\.md)\]\(docs/\1\) \| .+ \|$", book, scan.re.M))
    pages = {p.name for p in (scan.ROOT / "docs").glob("*.md")}
    assert pages <= rows, f"pages without a line in README.md's index: {sorted(pages - rows)}"
    assert len((scan.ROOT / "README.md").read_text().splitlines()) <= 150
