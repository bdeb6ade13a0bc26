"""The generated parts of the book (README.md and docs/), made from docs/data/numbers.json.

Three kinds, each checked by tests/test_book_numbers.py:
- a generated file: docs/results.md, all of it;
- a generated block inside a page, between `<!-- generated: NAME -->` and
  `<!-- /generated: NAME -->`, NAME a renderer of workflow/lib/book_blocks.py;
- a cited number: a link whose title names its key in numbers.json, and optionally a Python
  format spec, `[36](results.md#checks "n: checks.verdicts.PASS")`,
  `[1.7](results.md#the-main-job "n: main_job.wall_h .1f")`. Its text must be the value so
  formatted; regenerating rewrites it.

    /usr/bin/python3 -m workflow.lib.book publish results/numbers.json [--gallery]
        copies a run's numbers.json to docs/data/numbers.json (with --gallery its figures to
        docs/gallery/) and regenerates every generated part
    /usr/bin/python3 -m workflow.lib.book publish-reading jammed J/results/numbers.json
        keeps another reading's run beside the literal one: its numbers.json as
        docs/data/readings/jammed.json (cited as `readings.jammed.…`), the figures a reader
        compares between readings (READING_FIGURES) as docs/gallery/jammed/, and regenerates
    /usr/bin/python3 -m workflow.lib.book regenerate    from the committed docs/data/numbers.json
    /usr/bin/python3 -m workflow.lib.book check         exit 1 and say where the book disagrees
"""
import argparse
import datetime as _dt
import json
import re
import shutil
import sys
from pathlib import Path

from workflow.lib import book_blocks

ROOT = Path(__file__).resolve().parent.parent.parent
NUMBERS = "docs/data/numbers.json"
READINGS = "docs/data/readings"
# The figures where the packing state shows (the far field, the phi study, the force chains, the
# fabric, the force distribution): kept for every reading beside the literal one's.
READING_FIGURES = ("09", "15", "19", "20", "21")
# Bytes a committed figure may take; a larger PNG is stored with a 256-colour palette.
GALLERY_LIMIT = 300_000
PAGES = ("README.md", "docs/*.md")
GENERATED_FILES = {"docs/results.md": book_blocks.results_page}

BLOCK = re.compile(r"(<!-- generated: (?P<name>[\w-]+) -->\n)(?P<body>.*?)(<!-- /generated: (?P=name) -->)", re.S)
CITED = re.compile(r'\[(?P<text>[^\]\n]*)\]\((?P<link>[^)\s]*) "n: (?P<key>[\w.\-]+)(?: (?P<spec>[^"]+))?"\)')


class BookError(ValueError):
    """A block without a renderer or a cited key that numbers.json does not have."""


def load_numbers(root=ROOT):
    """docs/data/numbers.json, with every reading the book keeps under `readings` (by name)."""
    root = Path(root)
    numbers = json.loads((root / NUMBERS).read_text())
    readings = {p.stem: json.loads(p.read_text()) for p in sorted((root / READINGS).glob("*.json"))}
    if readings:
        numbers["readings"] = readings
    return numbers


def copy_figure(src, dst):
    """A run's figure into the gallery, within GALLERY_LIMIT (palette-quantised when larger)."""
    shutil.copy2(src, dst)
    if Path(dst).stat().st_size > GALLERY_LIMIT:
        from PIL import Image

        with Image.open(src) as im:
            im.convert("RGB").quantize(colors=256).save(dst, optimize=True)
    if Path(dst).stat().st_size > GALLERY_LIMIT:
        raise BookError(f"{src}: {Path(dst).stat().st_size} bytes even quantised, more than {GALLERY_LIMIT}")


def lookup(numbers, key):
    value = numbers
    for part in key.split("."):
        if isinstance(value, list) and part.isdigit() and int(part) < len(value):
            value = value[int(part)]
        elif isinstance(value, dict) and part in value:
            value = value[part]
        else:
            raise BookError(f"numbers.json has no {key!r} (stopped at {part!r})")
    return value


def formatted(value, spec=None):
    """How a cited number is written: with its spec, else integers whole, floats to 3 digits."""
    if value is None:
        return "—"
    if spec:
        return format(value, spec)
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.3g}"
    return str(value)


def pages(root=ROOT):
    root = Path(root)
    out = []
    for pattern in PAGES:
        out += sorted(root.glob(pattern))
    return [p for p in out if str(p.relative_to(root)) not in GENERATED_FILES]


def render_blocks(text, numbers):
    """`text` with every generated block made from `numbers`."""
    def block(m):
        fn = book_blocks.BLOCKS.get(m["name"])
        if fn is None:
            raise BookError(f"no renderer for the block {m['name']!r} (workflow/lib/book_blocks.py BLOCKS)")
        return m.group(1) + fn(numbers).rstrip("\n") + "\n" + m.group(4)

    return BLOCK.sub(block, text)


def render_cited(text, numbers):
    """`text` with every cited number written from `numbers`."""
    def cited(m):
        value = formatted(lookup(numbers, m["key"]), m["spec"])
        title = m["key"] + (f" {m['spec']}" if m["spec"] else "")
        return f'[{value}]({m["link"]} "n: {title}")'

    return CITED.sub(cited, text)


def _generated(root, numbers, render):
    out = {}
    for p in pages(root):
        text = p.read_text()
        new = render(text, numbers)
        if new != text:
            out[str(p.relative_to(root))] = (text, new)
    return out


def _first_difference(have, want):
    a, b = have.splitlines(), want.splitlines()
    n = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
    return n + 1, (a[n] if n < len(a) else "(end of file)"), (b[n] if n < len(b) else "(end of file)")


def stale_pages(root=ROOT, numbers=None):
    """{page: (line, what it has, what numbers.json makes)} for each generated file or block
    that differs from what numbers.json makes of it."""
    root = Path(root)
    numbers = numbers if numbers is not None else load_numbers(root)
    out = {}
    for name, fn in GENERATED_FILES.items():
        p = root / name
        have, want = (p.read_text() if p.exists() else ""), fn(numbers)
        if have != want:
            out[name] = _first_difference(have, want)
    for name, (have, want) in _generated(root, numbers, render_blocks).items():
        out[name] = _first_difference(have, want)
    return out


def disagreeing_numbers(root=ROOT, numbers=None):
    """[(page, line, text, key, what numbers.json gives)] for each cited number whose text is
    not its value; a key numbers.json lacks raises BookError."""
    root = Path(root)
    numbers = numbers if numbers is not None else load_numbers(root)
    out = []
    for p in pages(root):
        text = p.read_text()
        for m in CITED.finditer(text):
            want = formatted(lookup(numbers, m["key"]), m["spec"])
            if m["text"] != want:
                out.append((str(p.relative_to(root)), text.count("\n", 0, m.start()) + 1, m["text"], m["key"], want))
    return out


def regenerate(root=ROOT):
    root = Path(root)
    numbers = load_numbers(root)
    for name, fn in GENERATED_FILES.items():
        (root / name).write_text(fn(numbers))
    for name, (_, text) in _generated(root, numbers, lambda t, n: render_cited(render_blocks(t, n), n)).items():
        (root / name).write_text(text)


def publish(numbers_json, root=ROOT, gallery=False):
    """Copy a run's numbers.json into the book (recording where from and when) and regenerate."""
    root = Path(root)
    src = Path(numbers_json).resolve()
    doc = json.loads(src.read_text())
    old = load_numbers(root) if (root / NUMBERS).exists() else {}
    doc["published"] = {"date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    if gallery:
        figures = src.parent / "figures"
        for n in doc.get("figures", {}):
            copy_figure(figures / f"fig{n}.png", root / "docs" / "gallery" / f"fig{n}.png")
        doc["gallery"] = {k: doc["source"][k] for k in ("revision", "profile", "config", "date")}
    else:
        doc["gallery"] = old.get("gallery", {"revision": "unknown"})
    (root / NUMBERS).parent.mkdir(parents=True, exist_ok=True)
    (root / NUMBERS).write_text(json.dumps(doc, indent=1, ensure_ascii=False, sort_keys=True) + "\n")
    regenerate(root)


def publish_reading(name, numbers_json, root=ROOT, figures=READING_FIGURES):
    """Keep another reading's run in the book: its numbers.json as docs/data/readings/NAME.json
    and `figures` of its results/figures/ as docs/gallery/<name>/; then regenerate."""
    if not re.fullmatch(r"[a-z][a-z0-9_]*", name) or name == "literal":
        raise BookError(f"reading name {name!r}: lower-case letters, digits and _, and not 'literal'")
    root = Path(root)
    src = Path(numbers_json).resolve()
    doc = json.loads(src.read_text())
    doc["published"] = {"date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    gallery = root / "docs" / "gallery" / name
    gallery.mkdir(parents=True, exist_ok=True)
    for n in figures:
        copy_figure(src.parent / "figures" / f"fig{n}.png", gallery / f"fig{n}.png")
    doc["gallery"] = {**{k: doc["source"].get(k) for k in ("revision", "profile", "config", "date")},
                      "figures": list(figures)}
    out = root / READINGS / f"{name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=1, ensure_ascii=False, sort_keys=True) + "\n")
    regenerate(root)


def main(argv=None):
    p = argparse.ArgumentParser(prog="workflow.lib.book", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    pub = sub.add_parser("publish")
    pub.add_argument("numbers_json")
    pub.add_argument("--gallery", action="store_true", help="copy the run's figures to docs/gallery/ too")
    rd = sub.add_parser("publish-reading")
    rd.add_argument("name")
    rd.add_argument("numbers_json")
    rd.add_argument("--figures", default=",".join(READING_FIGURES), help="comma-separated figure numbers")
    sub.add_parser("regenerate")
    sub.add_parser("check")
    a = p.parse_args(argv)
    if a.cmd == "publish":
        publish(a.numbers_json, gallery=a.gallery)
    elif a.cmd == "publish-reading":
        publish_reading(a.name, a.numbers_json, figures=tuple(f.strip() for f in a.figures.split(",") if f.strip()))
    elif a.cmd == "regenerate":
        regenerate()
    else:
        bad = 0
        for name, (line, have, want) in stale_pages().items():
            print(f"{name}:{line}: is {have!r}\n  {NUMBERS} makes {want!r}", file=sys.stderr)
            bad += 1
        for name, line, text, key, want in disagreeing_numbers():
            print(f"{name}:{line}: cites {key} as {text!r}; {NUMBERS} gives {want!r}", file=sys.stderr)
            bad += 1
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
