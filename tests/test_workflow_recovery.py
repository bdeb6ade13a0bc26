"""After a kill of the workflow, whatever was killed, the same command again is the whole
recovery (workflow/lib/recovery.py, docs/workflow.md "Faults"): the kill lands in each rule
kind (simulate after its first checkpoint, reduce, study, figure, checks), Snakemake alone is
SIGKILLed (its job runs on without it), and the next run of the same command finishes with the
bytes of an uninterrupted run. The recovery's parts are tested on their own first."""
import os
import signal
import subprocess
import time
from base64 import urlsafe_b64encode
from pathlib import Path

import pytest
from conftest import ROOT, SNAKEMAKE, copy_workflow, snakemake

from workflow.lib import recovery
from shearcell_analysis import contract

FAKE = ROOT / "tests" / "fake_kernel.py"
KERNEL = ROOT / "build" / "bin" / "shearcell"
FAULT_YAML = "kernel:\n  output: {checkpoint_interval: 1.0}\n"


def _marker(work, out):
    """A Snakemake 7 incomplete marker for output `out` (its persistence layout)."""
    m = work / ".snakemake" / "incomplete" / urlsafe_b64encode(out.encode()).decode()
    m.parent.mkdir(parents=True, exist_ok=True)
    m.write_text("{}")
    return m


def _sealed(path):
    import h5py
    path.parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(path, "w", userblock_size=contract.USERBLOCK) as f:
        f["x"] = 1
    contract.seal_result(path)


def test_markers_are_read_and_outputs_kept_only_when_sealed_whole(tmp_path):
    work = tmp_path
    _sealed(work / "results/reduced/a.nc")
    (work / "results/figures").mkdir(parents=True)
    (work / "results/figures/fig04.png").write_bytes(b"half a png")
    _sealed(work / "results/studies/b.nc")
    data = bytearray((work / "results/studies/b.nc").read_bytes())
    data[-1] ^= 1
    (work / "results/studies/b.nc").write_bytes(bytes(data))      # renamed whole? no: damaged
    for out in ("results/reduced/a.nc", "results/figures/fig04.png", "results/studies/b.nc", "results/never/made.nc"):
        _marker(work, out)
    (work / ".snakemake/locks").mkdir(parents=True)
    (work / ".snakemake/locks/0.input.lock").write_text("x")
    assert sorted(recovery.incomplete_outputs(work / ".snakemake")) == sorted(
        ["results/reduced/a.nc", "results/figures/fig04.png", "results/studies/b.nc", "results/never/made.nc"])
    said = []
    recovery.recover(work, dry_run=True, say=said.append)
    assert len(said) == 4 and (work / ".snakemake/locks/0.input.lock").exists()   # a dry run changes nothing
    assert (work / "results/figures/fig04.png").exists()
    recovery.recover(work, say=said.append)
    assert (work / "results/reduced/a.nc").exists()                     # sealed and whole: kept
    assert not (work / "results/figures/fig04.png").exists() and (work / "results/figures/fig04.png.incomplete").exists()
    assert (work / "results/studies/b.nc.incomplete").exists()          # a broken seal: made again
    assert recovery.incomplete_outputs(work / ".snakemake") == {} and recovery.locks(work / ".snakemake") == []


def test_only_the_workflows_own_jobs_are_orphans(tmp_path):
    env = dict(os.environ, **{recovery.JOB_ENV: os.path.realpath(tmp_path)})
    job = subprocess.Popen(["sleep", "60"], cwd=tmp_path, env=env)
    other_env = {k: v for k, v in os.environ.items() if k != recovery.JOB_ENV}
    shell = subprocess.Popen(["sleep", "60"], cwd=tmp_path, env=other_env)   # a user's process, same directory
    try:
        time.sleep(0.2)
        found = recovery.orphans(tmp_path)
        assert job.pid in found and shell.pid not in found
        _marker(tmp_path, "results/x.nc")
        recovery.recover(tmp_path, say=lambda s: None)
        assert job.wait(timeout=30) == -signal.SIGTERM
        assert shell.poll() is None
    finally:
        for p in (job, shell):
            p.kill()
            p.wait()


def test_a_live_workflow_in_the_directory_is_left_alone(tmp_path):
    (tmp_path / ".snakemake/locks").mkdir(parents=True)
    (tmp_path / ".snakemake/locks/0.output.lock").write_text("x")
    fake_workflow = subprocess.Popen(["bash", "-c", "exec -a snakemake sleep 60"], cwd=tmp_path)
    try:
        time.sleep(0.2)
        assert recovery.live_workflows(tmp_path)
        assert recovery.recover(tmp_path, say=lambda s: None) == []
        assert (tmp_path / ".snakemake/locks/0.output.lock").exists()
    finally:
        fake_workflow.kill()
        fake_workflow.wait()


def _outputs(work):
    files = sorted(p for p in (work / "results").rglob("*")
                   if p.is_file() and p.suffix in (".h5", ".nc", ".json") and "benchmarks" not in p.parts)
    return {str(p.relative_to(work)): p.read_bytes() for p in files}


def _args(kernel, target, *extra):
    return [target, "--cores", "2", "--configfile", "config/smoke.yaml", "fault.yaml", "--config",
            f"kernel_bin={kernel}", *extra]


def _prepared(path):
    work = copy_workflow(path)
    (work / "fault.yaml").write_text(FAULT_YAML)
    return work


def _kill_workflow_when(work, args, started, deadline_s=1800):
    """Run the workflow, SIGKILL its Snakemake process alone the moment `started(work)` holds;
    return what `started` saw."""
    proc = subprocess.Popen([SNAKEMAKE, *args], cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + deadline_s
    seen = None
    while proc.poll() is None and time.time() < deadline:
        seen = started(work)
        if seen:
            proc.kill()
            break
        time.sleep(0.01)
    proc.wait()
    return seen


def _marked(pattern):
    def started(work):
        outs = recovery.incomplete_outputs(work / ".snakemake")
        return [o for o in outs if Path(o).match(pattern)]
    return started


# (kind, target, the outputs removed so that only jobs of this kind and after it run, the
# marker pattern that says a job of the kind has started)
KINDS = [("reduce", "results/studies/base.nc", ["results/reduced/*.nc", "results/studies/*.nc"], "results/reduced/*.nc"),
         ("study", "results/studies/base.nc", ["results/studies/base.nc"], "results/studies/*.nc"),
         ("figure", "results/figures/fig04.png", ["results/figures/fig04.*"], "results/figures/fig04.pdf"),
         ("checks", "results/checks.json", ["results/checks.json", "results/checks.md"], "results/checks.json")]


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A workflow of the smoke config (fake kernel) run to the end for every target used below:
    the bytes each kind's recovery must give back, and the tree each kind's test starts from."""
    work = _prepared(tmp_path_factory.mktemp("finished"))
    for target in ("results/checks.json", "results/figures/fig04.png"):
        res = snakemake(_args(FAKE, target), work)
        assert res.returncode == 0, res.stderr[-3000:]
    return work, _outputs(work)


@pytest.mark.parametrize("kind,target,remove,pattern", KINDS, ids=[k[0] for k in KINDS])
def test_a_kill_in_each_rule_kind_then_the_same_command_finishes(tmp_path, finished, kind, target, remove, pattern):
    import shutil
    done, expected = finished
    work = tmp_path / "w"
    shutil.copytree(done, work, symlinks=True)      # mtimes kept: only the removed outputs are remade
    for pat in remove:
        for p in work.glob(pat):
            p.unlink()
    seen = _kill_workflow_when(work, _args(FAKE, target), _marked(pattern))
    assert seen, f"the workflow ended before a {kind} job started"
    print(f"\n{kind}: killed while {seen} was being made")
    res = snakemake(_args(FAKE, target), work)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    assert "killed workflow" in res.stdout + res.stderr
    got = _outputs(work)
    assert set(got) <= set(expected)
    for name, data in got.items():
        assert expected[name] == data, f"{name} differs from the uninterrupted run's"
    assert (work / target).exists() and (target not in expected or target in got)
    assert "Nothing to be done" in snakemake([*_args(FAKE, target), "-n"], work).stdout


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
def test_a_kill_after_the_first_checkpoint_resumes_the_kernel(tmp_path):
    target = "results/studies/base.nc"
    ref = _prepared(tmp_path / "ref")
    res = snakemake(_args(KERNEL, target), ref)
    assert res.returncode == 0, res.stderr[-3000:]
    expected = _outputs(ref)

    work = _prepared(tmp_path / "killed")
    ckpts = lambda w: list(w.glob("results/runs/*/run.h5.ckpt"))  # noqa: E731
    seen = _kill_workflow_when(work, _args(KERNEL, target), ckpts)
    assert seen, "the kernel wrote no checkpoint before the run ended"
    # the kernel does not run on without its workflow: it checkpoints and stops
    deadline = time.time() + 60
    while recovery.orphans(work) and time.time() < deadline:
        time.sleep(0.2)
    assert not recovery.orphans(work), "the kernel went on after its workflow was killed"
    assert not list(work.glob("results/runs/*/run.h5")) and ckpts(work)

    res = snakemake(_args(KERNEL, target), work)        # the same command, nothing else
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    (log,) = (work / "logs/simulate").glob("*.log")
    assert "resuming from" in log.read_text()
    got = _outputs(work)
    assert sorted(got) == sorted(expected)
    for name in expected:
        assert got[name] == expected[name], f"{name} differs from the uninterrupted run's"


def test_a_damaged_reduced_run_and_study_are_set_aside_and_remade(tmp_path, finished):
    """Downstream files are sealed too: a flipped byte in a reduced run and in a study file is
    found while the DAG is built, each moved to <file>.damaged with a line in <file>.damage.log,
    and both are made again with the bytes they had; a dry run only says so."""
    import shutil
    done, expected = finished
    work = tmp_path / "w"
    shutil.copytree(done, work, symlinks=True)
    study = work / "results/studies/base.nc"
    (reduced,) = [p for p in sorted(work.glob("results/reduced/*.nc"))
                  if str(p.relative_to(work)) in expected][:1]
    for p in (study, reduced):
        data = bytearray(p.read_bytes())
        data[len(data) // 2] ^= 0xFF
        p.write_bytes(bytes(data))
    args = [str(reduced.relative_to(work)), *_args(FAKE, "results/studies/base.nc")]
    dry = snakemake([*args, "-n"], work)
    assert dry.returncode == 0 and not list(work.glob("results/**/*.damaged"))
    res = snakemake(args, work)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    for p in (study, reduced):
        name = str(p.relative_to(work))
        assert Path(f"{p}.damaged").exists(), name
        log = Path(f"{p}.damage.log").read_text()
        assert log.count("\n") == 1 and "moved to" in log, log
        assert p.read_bytes() == expected[name], f"{name} remade with other bytes"
