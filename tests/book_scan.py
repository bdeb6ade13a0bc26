"""What tests/test_book_standalone.py looks for in the tracked files: words about how the
project was developed instead of what it is, repository paths that do not exist, and
references to files outside the repository."""
import fnmatch
import functools
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

TEXT_SUFFIXES = {".md", ".py", ".smk", ".sh", ".yaml", ".yml", ".json", ".hpp", ".cpp", ".h", ".txt", ".cmake",
                 ".toml", ".cfg", ".ini", ".schema"}
TEXT_NAMES = {"Snakefile", "CMakeLists.txt", "run", "slurm-local", ".gitignore"}

# Each pattern is joined from parts so that this file does not match itself.
HISTORY = [re.compile(p, re.I) for p in (
    r"\bissues?\s+#?\d+", r"(?<![\w&/])#\d{1,3}\b(?!\s*[-–]?\s*\d)",
    r"\bthis\s+" + "commit", r"\buntil\s+" + "now", r"\bformer" + r"ly\b", r"\bthe\s+former\b",
    r"\bpreviously\b", r"\b(?:this|previous|next|earlier|last|that)\s+" + r"(?:working\s+)?sessions?\b",
    r"\bworking\s+" + "period", r"\bbefore\s+the\s+" + r"fix\b",
    r"\bhas\s+since\b", r"\bsince\s+then\b", r"\bused\s+to\s+(?:be|slow|give|take|run|fail|pass|read)\b",
    r"\bthe\s+old\s+kernel\b", r"\bnow\s+(?:reads|counts|prints|writes|fails|passes|uses)\b",
)] + [re.compile(p) for p in (
    # the seed sets of earlier full runs, named as a history rather than by their seeds
    r"\bC" + r"8\b", r"\bseed\s+sets?\s+[ABCPQ]\b", r"\b(?:pool|runs?|set)\s+[ABCPQ]\b(?![\w/-])",
)]

# The files others own, with the number of lines that still match: each owner's branch cleans
# its own. A file cleaned must leave this table, a new match anywhere fails.
HISTORY_KNOWN = {}

REPO_TOP = ("kernel", "workflow", "docs", "config", "tests", "shearcell_analysis", "paper_checks", "figures",
            "bench", "tools", "examples", "cmake", ".ci")
# A path into one of the repository's top folders, as prose and comments write it.
PATH = re.compile(r"(?<![\w./-])((?:" + "|".join(re.escape(t) for t in REPO_TOP) + r")/[\w.*{}<>\[\]/&;-]*[\w*}>\]/])")
TOP_FILES = re.compile(r"(?<![\w./-])(README\.md|install\.sh|test\.sh|CMakeLists\.txt)(?![\w.-])")
OUTSIDE = [re.compile(p) for p in (r"(?<![\w/])shared/", r"\bDIGEST\b", r"COORDINATION\.md", r"\.\./shared",
                                     r"/work/(?:main|runs|wt)\b")]
# The files others own that still name something outside the repository, with their counts.
OUTSIDE_KNOWN = {}
# Paths named before the branch that adds them lands: docs/checks.md (the checks' page) and the
# jammed reading's files.
PATHS_KNOWN = {}


@functools.lru_cache(maxsize=None)
def checkout():
    """Every file of a fresh clone of the working tree, and every folder above one."""
    names = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           capture_output=True, text=True, check=True).stdout.split("\0")
    names = [n for n in names if n and (ROOT / n).is_file()]
    folders = {str(Path(n).parent) for n in names} | {str(q) for n in names for q in Path(n).parents}
    return tuple(names), frozenset(names) | frozenset(folders)


def tracked_text_files():
    out = []
    for n in checkout()[0]:
        p = ROOT / n
        if p.is_file() and (p.suffix in TEXT_SUFFIXES or p.name in TEXT_NAMES) and "fuzz_regressions" not in n:
            out.append(n)
    return sorted(out)


def matches(patterns, name):
    """[(line number, line)] of `name` that match any of `patterns`."""
    hits = []
    for i, line in enumerate((ROOT / name).read_text(errors="replace").splitlines(), 1):
        if any(p.search(line) for p in patterns):
            hits.append((i, line.strip()))
    return hits


# Paths the workflow writes below results/ (the results page names its figures relative to
# it) and scratch files a script makes: not in a checkout, so not looked for.
MADE = re.compile(r"^figures/fig[^/]*\.(?:png|pdf)$|\.tmp$")


def _candidates(token):
    """The glob a named path stands for: placeholders (<id>, {n}, NN, *, …) become *."""
    t = token.rstrip(".,;:)")
    if t.endswith("]") and "[" not in t:
        t = t.rstrip("]")
    t = t.replace("&lt;", "<").replace("&gt;", ">")
    t = re.sub(r"<[^>]*>?|\{[^}]*\}?|\[[^\]]*\]|NN|\bN\b|\b[A-Z]{2,}\b(?=\.)|…", "*", t)
    return t


def _module_attribute(pattern, existing):
    """tests/synthetic_results.head_on: a module and a name in it."""
    head, _, tail = pattern.rpartition(".")
    return bool(head) and not tail.isdigit() and "/" not in tail and f"{head}.py" in existing


def missing_paths(name):
    """[(line, path)] of repository paths named in `name` that exist nowhere in the checkout.
    Outputs (results/, logs/, build/) are not named here: they are not in a checkout."""
    text = (ROOT / name).read_text(errors="replace")
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        for m in list(PATH.finditer(line)) + list(TOP_FILES.finditer(line)):
            token = m.group(1)
            pattern = _candidates(token).rstrip("/")
            if not pattern or "//" in pattern or MADE.search(pattern):
                continue
            existing = checkout()[1]
            found = (any(fnmatch.fnmatchcase(e, pattern) for e in existing) if "*" in pattern
                     else pattern in existing or _module_attribute(pattern, existing))
            if not found and (i, pattern) not in out:
                out.append((i, pattern))
    return out
