"""Is every quote we attribute to the paper in the paper? Checks each `paper:` of claims.yaml (and
each row of data/experiment.csv whose source is the paper) against a copy of the paper's text
that the user supplies; the paper is not distributed with the project.

    python3 -m paper_checks.quotes PAPER.txt [--claims paper_checks/claims.yaml] [--md quotes.md]
                                   [--experiment paper_checks/data/experiment.csv]

The text may be an OCR of the printed paper: two columns read across, words run together,
hyphenated line ends, symbols garbled (μ read as u, minus signs dropped). Both sides are reduced
to lower-case letters and digits (Greek letters and sub/superscripts to their nearest Latin
letter or digit), and each fragment of a quote (quotes elide with "…") is aligned to the text
with free ends (an edit distance that costs nothing before and after the match). A fragment is

  found            its best alignment keeps at least MIN_SCORE of its characters (jumping over
                   lines of the other column inside it at the cost of SKIP characters each), or
                   it does so in a few runs of its words (an OCR of two columns can put a
                   sentence's end before its start), and every number it states is in the
                   matched text,
  numbers differ   it is found, but a number it states is not in the matched text (OCR mangles
                   exponents, so a person has to look),
  not found        otherwise.

Exit status: 0 when every quote is found or differs only in numbers, 1 when one is not found.
"""
from __future__ import annotations

import argparse
import re
import sys
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

MIN_SCORE = 0.8         # fraction of a fragment's characters that survive the OCR
MIN_FRAGMENT = 12       # shorter fragments are too unspecific to verify ("… and also …")
SKIP = 4                # the cost of jumping over the other column's lines inside a sentence
MIN_PIECE = 16          # the shortest run of a broken sentence that counts as found
MAX_PIECES = 3          # a quote in more runs than this is not the paper's sentence
FOUND, NUMBERS_DIFFER, NOT_FOUND = "found", "numbers differ", "not found"

# nearest Latin letter for the Greek and other symbols quotes use; the OCR renders them so or
# drops them, and the alignment forgives the rest
SYMBOLS = {"μ": "u", "φ": "p", "α": "a", "γ": "y", "η": "n", "ω": "w", "σ": "s", "δ": "d",
           "ξ": "e", "θ": "o", "ρ": "p", "ν": "v", "π": "n", "×": "x", "·": "", "⟨": "", "⟩": "",
           "−": "", "–": "", "—": "", "…": "", "≈": "", "≤": "", "≥": "", "°": ""}


def normalise(text: str) -> str:
    """Lower-case letters and digits only, hyphenated line breaks joined."""
    text = re.sub(r"-\s*\n\s*", "", text)
    out = []
    for ch in text:
        ch = SYMBOLS.get(ch, ch)
        for c in unicodedata.normalize("NFKD", ch):   # ⁻⁵ -> 5, é -> e
            if c.isascii() and c.isalnum():
                out.append(c.lower())
    return "".join(out)


def fragments(quote: str) -> list[str]:
    """The parts of a quote between elisions ("…", "..."), each long enough to verify."""
    parts = re.split(r"…|\.\.\.", quote)
    return [p.strip() for p in parts if len(normalise(p)) >= MIN_FRAGMENT]


def best_alignment(frag: str, text: str, skip: int = 0):
    """(edit distance, end index in text) of the best free-ended alignment of frag in text
    (Sellers' algorithm; each row's horizontal moves by a running minimum). skip > 0 lets the
    alignment jump over any stretch of the text for that fixed cost: the other column's lines
    that an OCR puts inside a sentence."""
    t = np.frombuffer(text.encode("ascii"), dtype=np.uint8)
    idx = np.arange(t.size + 1)
    row = np.zeros(t.size + 1, dtype=np.int64)          # free start anywhere in the text
    for i, ch in enumerate(frag.encode("ascii"), start=1):
        best = np.empty_like(row)
        best[0] = i
        best[1:] = np.minimum(row[:-1] + (t != ch), row[1:] + 1)
        new = np.minimum.accumulate(best - idx) + idx
        if skip:
            jump = np.minimum.accumulate(best)[:-1] + skip
            new[1:] = np.minimum(new[1:], jump)
        row = new
    end = int(np.argmin(row))
    return int(row[end]), end


def _numbers(fragment: str) -> list[str]:
    """The numbers a fragment states, as digits (2.4 -> 24): each must be in the matched text."""
    return [n.replace(".", "") for n in re.findall(r"\d+(?:\.\d+)?", fragment)]


@dataclass
class Match:
    status: str
    score: float
    pieces: int = 0              # 1: in one run of text; more: broken by the other column
    where: str = ""              # the matched text, normalised
    missing_numbers: list = field(default_factory=list)


def _align(piece: str, text: str, start: int, span):
    """(score, end, matched text) of piece in text[start:start + span] (all of it for None);
    the matched text, found by aligning both reversed from the end, reaches a few characters
    past both ends."""
    hay = text[start:] if span is None else text[start:start + span]
    if not hay:
        return 0.0, start, ""
    dist, end = best_alignment(piece, hay, SKIP)
    _, back = best_alignment(piece[::-1], hay[:end][::-1], SKIP)
    return 1.0 - dist / len(piece), start + end, hay[max(0, end - back - 6): end + 6]


def match_fragment(frag: str, text: str) -> Match:
    """The fragment aligned as a whole (jumping over interjected lines at a cost), or else as
    the longest run of its words that matches, then the rest the same way, anywhere in the text
    (a two-column OCR can put a sentence's end before its start), in at most MAX_PIECES runs of
    at least MIN_PIECE characters."""
    words = frag.split()
    pieces, scores, where = 0, [], []
    whole = _align(normalise(frag), text, 0, None)
    if whole[0] >= MIN_SCORE:
        pieces, scores, where, words = 1, [whole[0]], [whole[2]], []
    while words:
        found = None
        for k in range(len(words), 0, -1):
            piece = normalise(" ".join(words[:k]))
            if len(piece) < MIN_PIECE:
                break
            score, _, window = _align(piece, text, 0, None)
            if score >= MIN_SCORE:
                found = (k, score, window)
                break
        if found is None or pieces >= MAX_PIECES:
            return Match(NOT_FOUND, whole[0], pieces)
        k, score, window = found
        pieces += 1
        scores.append(score)
        where.append(window)
        words = words[k:]
    joined = "".join(where)
    missing = [n for n in _numbers(frag) if n not in joined]
    return Match(NUMBERS_DIFFER if missing else FOUND, min(scores), pieces, " | ".join(where), missing)


def check_quote(quote: str, text: str) -> tuple[str, list[tuple[str, Match]]]:
    """Status of a whole quote (the worst of its fragments) and each fragment's match."""
    parts = [(fr, match_fragment(fr, text)) for fr in fragments(quote)]
    if not parts:
        return NOT_FOUND, []
    order = (FOUND, NUMBERS_DIFFER, NOT_FOUND)
    return max((m.status for _, m in parts), key=order.index), parts


def quotes_of(claims_doc, experiment_rows=()) -> list[tuple[str, str]]:
    """(where, quote) of every text the project attributes to the paper."""
    out = []
    for c in claims_doc["claims"]:
        if c.get("paper"):
            out.append((f"claims.yaml {c['id']}", c["paper"]))
        for fr in c.get("freedoms", []):
            if fr.get("fixed_by"):
                out.append((f"claims.yaml {c['id']} / {fr['name']}", fr["fixed_by"]))
    for name, rule in claims_doc.get("rules", {}).items():
        for q in rule.get("text", []):
            out.append((f"claims.yaml rules.{name}", q))
    for r in experiment_rows:
        if r.get("quote"):
            out.append((f"data/experiment.csv {r['id']}", r["quote"]))
    return out


def report(items, text) -> tuple[list[str], int]:
    lines = ["| where | status | score | quote |", "|---|---|---|---|"]
    bad = 0
    for where, quote in items:
        status, parts = check_quote(quote, text)
        bad += status == NOT_FOUND
        score = min((m.score for _, m in parts), default=0.0)
        extra = ""
        missing = sorted({n for _, m in parts for n in m.missing_numbers})
        if missing:
            extra = f" (not in the matched text: {', '.join(missing)})"
        q = " ".join(quote.split()).replace("|", "\\|")
        runs = max((m.pieces for _, m in parts), default=0)
        if status != NOT_FOUND and runs > 1:
            extra += f" (in {runs} runs)"
        lines.append(f"| {where} | {status}{extra} | {score:.2f} | {q} |")
    return lines, bad


def main(argv=None) -> int:
    from . import claims, experiment_data as experiment
    p = argparse.ArgumentParser(prog="paper_checks.quotes", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("paper", help="a text file of the paper (e.g. an OCR of the PDF)")
    p.add_argument("--claims", default=str(claims.DEFAULT_CLAIMS))
    p.add_argument("--experiment", default=str(experiment.DEFAULT_CSV), help="data/experiment.csv")
    p.add_argument("--md", help="write the table here as well")
    a = p.parse_args(argv)
    text = normalise(Path(a.paper).read_text(encoding="utf-8", errors="replace"))
    items = quotes_of(claims.load(a.claims), experiment.load(Path(a.experiment)))
    lines, bad = report(items, text)
    out = "\n".join(lines) + "\n"
    if a.md:
        Path(a.md).write_text(out, encoding="utf-8")
    sys.stdout.write(out)
    print(f"paper_checks.quotes: {len(items) - bad} of {len(items)} quotes found in {a.paper}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
