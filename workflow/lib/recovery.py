"""After a killed workflow, the same command again is the whole recovery (docs/workflow.md, "Faults").

A SIGKILL of Snakemake (or a lost node) leaves three things behind: its lock
(.snakemake/locks), the markers of the jobs it had started (.snakemake/incomplete), and those
jobs themselves, still running without it (a kernel run finishes and renames its run.h5 into
place, which Snakemake then calls incomplete). Called while the DAG is built, in the main
process, when no other workflow runs in this directory, `recover` ends the orphaned jobs
(SIGTERM: a kernel checkpoints first, and simulate.sh resumes it next time), keeps each output
of theirs that carries a valid seal (a file that is sealed was renamed into place whole) and
moves every other output aside, then clears the markers and the lock. A dry run reports
what a run will do and changes nothing.
"""
from __future__ import annotations

import os
import signal
import time
from base64 import urlsafe_b64decode
from pathlib import Path

from shearcell_analysis import contract

SNAKEMAKE_DIR = Path(".snakemake")
SEALED_SUFFIXES = (".h5", ".nc")


def _cmdline(pid):
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
    except OSError:
        return []


def _cwd(pid):
    try:
        return os.path.realpath(f"/proc/{pid}/cwd")
    except OSError:
        return None


def _ppid(pid):
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
        return int(stat.rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return 0


def _ancestors(pid):
    out = set()
    while pid > 1 and pid not in out:
        out.add(pid)
        pid = _ppid(pid)
    return out


def _is_workflow(argv):
    """A Snakemake main process: `snakemake ...` or `python3 ... snakemake ...`."""
    names = [os.path.basename(a.decode(errors="replace")) for a in argv[:3]]
    return "snakemake" in names or (len(argv) > 2 and argv[1] == b"-m" and argv[2] == b"snakemake")


def _processes():
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            yield int(entry.name)


def live_workflows(workdir, me=None):
    """Snakemake processes whose working directory is workdir, other than this one and its
    ancestors (a workflow's cluster job or `snakemake --unlock` is not another workflow)."""
    workdir = os.path.realpath(workdir)
    mine = _ancestors(me or os.getpid())
    return [p for p in _processes() if p not in mine and _cwd(p) == workdir and _is_workflow(_cmdline(p))]


# Every job of the workflow runs with this variable set to the working directory (the shell
# prefix in the Snakefile; a job's children inherit it): how its processes are told from any
# other process that happens to work in the same directory (a user's shell, an editor).
JOB_ENV = "SHEARCELL_WORKFLOW_JOB"


def _is_job_of(pid, workdir):
    try:
        env = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    except OSError:
        return False
    return f"{JOB_ENV}={workdir}".encode() in env


def orphans(workdir, me=None):
    """The job processes of a workflow of workdir (JOB_ENV) other than this process and its
    ancestors: with no workflow alive here, jobs whose workflow is gone."""
    workdir = os.path.realpath(workdir)
    mine = _ancestors(me or os.getpid())
    return [p for p in _processes() if p not in mine and not _zombie(p) and _is_job_of(p, workdir)]


def incomplete_outputs(snakemake_dir=SNAKEMAKE_DIR):
    """{output path: marker file} of the jobs Snakemake started and never saw end."""
    root = Path(snakemake_dir) / "incomplete"
    out = {}
    if not root.is_dir():
        return out
    for path in root.rglob("*"):
        if not path.is_file() or path.name == "migration_underway":
            continue
        parts = [p.lstrip("@") for p in path.relative_to(root).parts]
        try:
            out[urlsafe_b64decode("".join(parts).encode()).decode()] = path
        except (ValueError, UnicodeDecodeError):
            continue
    return out


def locks(snakemake_dir=SNAKEMAKE_DIR):
    d = Path(snakemake_dir) / "locks"
    return sorted(d.glob("*.lock")) if d.is_dir() else []


def _end(pids, grace=60.0):
    for p in pids:
        try:
            os.kill(p, signal.SIGTERM)
        except ProcessLookupError:
            pass
    deadline = time.monotonic() + grace
    alive = list(pids)
    while alive and time.monotonic() < deadline:
        time.sleep(0.1)
        alive = [p for p in alive if Path(f"/proc/{p}").exists() and not _zombie(p)]
    for p in alive:
        try:
            os.kill(p, signal.SIGKILL)
        except ProcessLookupError:
            pass


def _zombie(pid):
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"
    except (OSError, IndexError):
        return True


def recover(workdir=".", dry_run=False, say=print):
    """Undo what a killed workflow left in workdir (see the module docstring). Returns the list
    of what was (or, in a dry run, would be) done, in words."""
    workdir = Path(workdir)
    sm = workdir / SNAKEMAKE_DIR
    held, started = locks(sm), incomplete_outputs(sm)
    if not held and not started:
        return []
    if live_workflows(workdir):
        return []    # another workflow runs here: its lock is real, and Snakemake says so
    done = []
    jobs = orphans(workdir)
    if jobs:
        done.append(f"ended {len(jobs)} job process(es) left running by a killed workflow (SIGTERM; a kernel "
                    "checkpoints first): {}".format(" ".join(map(str, jobs))))
        if not dry_run:
            _end(jobs)
    for out, marker in sorted(started.items()):
        path = workdir / out
        if path.exists():
            whole = path.suffix in SEALED_SUFFIXES and contract.checksum_problem(path) is None
            if whole:
                done.append(f"{out}: written whole by a job of a killed workflow (its seal checks out): kept")
            else:
                done.append(f"{out}: left by a job of a killed workflow: moved to {out}.incomplete and made again")
                if not dry_run:
                    os.replace(path, f"{path}.incomplete")
        if not dry_run:
            marker.unlink(missing_ok=True)
    if held:
        done.append(f"removed the lock of a killed workflow ({len(held)} lock files in .snakemake/locks)")
        if not dry_run:
            for lock in held:
                lock.unlink(missing_ok=True)
    for line in done:
        say(("a run without -n: " if dry_run else "") + line)
    return done
