"""Which sealed files of the plan fail their checksum (shearcell_analysis.contract.verify_result):
the run files, the reduced runs and the study files.

Called while the DAG is built (the Snakefile): a file that fails is moved to <file>.damaged
and a line is appended to its damage log, <file>.damage.log. That log is an input of every
rule that reads the file (reduce_run reads run files, make_study reduced runs, the figures
and the checks study files), so the new line makes that job rerun, which needs the file,
which is made again; everything made from it follows by mtime. (A missing file alone is not
remade while what was made from it is up to date: Snakemake treats it as a deleted
intermediate.) Hashing every file at every invocation would cost seconds on the paper's
~2 GB of run files, so a file that passed is remembered by (size, mtime, ctime, inode) in
.snakemake/shearcell/verified.json and hashed again only once it changed; every reader checks
the seal in full anyway (contract.read_run, contract.open_dataset), so damage that keeps a
file's metadata (bit rot) is still found before a number is computed from it.
"""
import json
import os
from pathlib import Path

from shearcell_analysis import contract

CACHE = Path(".snakemake") / "shearcell" / "verified.json"


def _key(st):
    return [st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino]


def damaged(paths, cache=CACHE):
    """{path: message naming it} for each existing file of paths that fails its checksum."""
    cache = Path(cache)
    try:
        known = json.loads(cache.read_text())
    except (OSError, ValueError):
        known = {}
    seen, bad = {}, {}
    for p in map(str, paths):
        try:
            st = os.stat(p)
        except FileNotFoundError:
            continue
        if known.get(p) == _key(st):
            seen[p] = known[p]
            continue
        try:
            contract.verify_result(p)
            seen[p] = _key(st)
        except contract.ChecksumError as e:
            bad[p] = str(e)
    if seen != known:
        try:
            cache.parent.mkdir(parents=True, exist_ok=True)
            tmp = cache.with_name(f"{cache.name}.{os.getpid()}")
            tmp.write_text(json.dumps(seen, sort_keys=True))
            os.replace(tmp, cache)
        except OSError:
            pass   # a cache that cannot be written costs time, not correctness
    return bad


def damage_log(path):
    """The log beside a sealed file that records each time it was found damaged."""
    return f"{path}.damage.log"


def set_aside(path, problem):
    """Move a damaged result out of the way (kept for inspection), log why, and return its
    new name."""
    import time

    dest = f"{path}.damaged"
    os.replace(path, dest)
    with open(damage_log(path), "a") as fh:
        fh.write(f"{time.strftime('%Y-%m-%dT%H:%M:%S%z')} {problem}; moved to {dest}\n")
    return dest
