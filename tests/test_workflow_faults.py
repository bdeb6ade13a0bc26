"""Faults of the workflow, for real: a SIGKILL of the whole workflow mid-simulation (then the
same command again clears what it left, resumes the kernel from its checkpoint and finishes with the same
bytes as an uninterrupted run), and a damaged result file (found by its checksum, moved aside
and simulated again)."""
import os
import signal
import subprocess
import time

import pytest
from conftest import ROOT, SNAKEMAKE, copy_workflow, snakemake

from shearcell_analysis import contract

KERNEL = ROOT / "build" / "bin" / "shearcell"
TARGET = "results/studies/base.nc"
# the smoke cell, checkpointing every simulated second (a few tenths of a second of wall time)
FAULT_YAML = "kernel:\n  output: {checkpoint_interval: 1.0}\n"


def args(kernel, *extra):
    return [TARGET, "--cores", "1", "--configfile", "config/smoke.yaml", "fault.yaml",
            "--config", f"kernel_bin={kernel}", *extra]


def prepared(path, kernel):
    work = copy_workflow(path)
    (work / "fault.yaml").write_text(FAULT_YAML)
    return work


def outputs(work):
    files = sorted(p for p in (work / "results").rglob("*") if p.is_file() and p.suffix in (".h5", ".nc", ".json"))
    return {str(p.relative_to(work)): p.read_bytes() for p in files}


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
def test_sigkill_of_the_workflow_then_the_next_run_finishes_byte_identical(tmp_path):
    ref = prepared(tmp_path / "ref", KERNEL)
    res = snakemake(args(KERNEL), ref)
    assert res.returncode == 0, res.stderr[-3000:]
    expected = outputs(ref)
    run_h5 = [k for k in expected if k.endswith("run.h5")]
    assert len(run_h5) == 1 and "results/studies/base.nc" in expected

    work = prepared(tmp_path / "killed", KERNEL)
    proc = subprocess.Popen([SNAKEMAKE, *args(KERNEL)], cwd=work, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ckpt = work / (run_h5[0] + ".ckpt")
    deadline = time.time() + 300
    while not ckpt.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    assert ckpt.exists(), "the kernel wrote no checkpoint before the run ended"
    time.sleep(0.3)
    os.killpg(proc.pid, signal.SIGKILL)          # the workflow and its kernel, as a power cut would
    proc.wait()
    assert not (work / run_h5[0]).exists() and ckpt.exists()

    # the same command again, nothing typed in between: the lock and the markers the killed
    # workflow left are cleared, and the kernel resumes from its last checkpoint
    res = snakemake(args(KERNEL), work)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    assert "killed workflow" in res.stdout + res.stderr
    log = (work / "logs/simulate" / (run_h5[0].split("/")[2] + ".log")).read_text()
    assert "resuming from" in log, log[-2000:]
    got = outputs(work)
    assert sorted(got) == sorted(expected)
    for name in expected:
        assert got[name] == expected[name], f"{name} differs from the uninterrupted run's"
    assert not list(work.glob("results/runs/*/run.h5.ckpt*"))


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
def test_a_checkpoint_of_another_kernel_build_is_not_resumed(tmp_path):
    """simulate.sh keeps the kernel's SHA-256 beside the checkpoint: a rebuilt kernel starts
    afresh instead of finishing an old build's run."""
    work = prepared(tmp_path / "w", KERNEL)
    res = snakemake([*args(KERNEL), "--until", "run_config"], work)
    assert res.returncode == 0, res.stderr[-2000:]
    (cfg,) = work.glob("results/runs/*/config.json")
    out = cfg.with_name("run.h5")
    subprocess.run([str(KERNEL), "run", str(cfg), "-o", str(out), "--stop-at", "2.0", "--quiet"], capture_output=True)
    assert out.with_name("run.h5.ckpt").exists()
    out.with_name("run.h5.ckpt.kernel").write_text("0" * 64 + "\n")
    res = snakemake(args(KERNEL), work)
    assert res.returncode == 0, res.stderr[-2000:]
    log = (work / "logs/simulate" / f"{cfg.parent.name}.log").read_text()
    assert "written by another kernel build: starting afresh" in log and "resuming" not in log
    contract.verify_result(out)


def test_a_damaged_result_is_found_moved_aside_and_simulated_again(tmp_path):
    fake = ROOT / "tests" / "fake_kernel.py"
    work = prepared(tmp_path / "w", fake)
    res = snakemake(args(fake), work)
    assert res.returncode == 0, res.stderr[-3000:]
    (run,) = work.glob("results/runs/*/run.h5")
    reduced = work / "results/reduced" / f"{run.parent.name}.nc"
    before = reduced.read_bytes()
    data = bytearray(run.read_bytes())
    data[len(data) // 2] ^= 0x10
    run.write_bytes(bytes(data))

    # a dry run says what a run will do and changes nothing
    res = snakemake([*args(fake), "-n"], work)
    text = res.stdout + res.stderr
    assert res.returncode == 0 and f"{run.relative_to(work)}: SHA-256 mismatch" in text, text[-3000:]
    assert "a run without -n moves it" in text and run.exists()

    res = snakemake(args(fake), work)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "moved to" in res.stdout + res.stderr and run.with_name("run.h5.damaged").exists()
    contract.verify_result(run)
    assert reduced.read_bytes() == before          # the same numbers, from a file that checks out
    assert "Nothing to be done" in snakemake([*args(fake), "-n"], work).stdout


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
def test_a_checkpoint_of_another_config_is_refused_and_the_run_starts_afresh(tmp_path):
    """The kernel refuses (exit 2) a checkpoint written with another config; simulate.sh then
    runs from the start, and the result is the uninterrupted run's."""
    import hashlib
    import json
    work = prepared(tmp_path / "w", KERNEL)
    res = snakemake([*args(KERNEL), "--until", "run_config"], work)
    assert res.returncode == 0, res.stderr[-2000:]
    (cfg,) = work.glob("results/runs/*/config.json")
    other = json.loads(cfg.read_text())
    other["seed"] = 99
    (tmp_path / "other.json").write_text(json.dumps(other))
    out = cfg.with_name("run.h5")
    subprocess.run([str(KERNEL), "run", str(tmp_path / "other.json"), "-o", str(out), "--stop-at", "2.0", "--quiet"],
                   capture_output=True)
    assert out.with_name("run.h5.ckpt").exists()
    out.with_name("run.h5.ckpt.kernel").write_text(hashlib.sha256(KERNEL.read_bytes()).hexdigest() + "\n")
    res = snakemake(args(KERNEL), work)
    assert res.returncode == 0, res.stderr[-2000:]
    log = (work / "logs/simulate" / f"{cfg.parent.name}.log").read_text()
    assert "resuming from" in log and "refused" in log and "starting afresh" in log, log[-2000:]
    fresh = tmp_path / "fresh.h5"
    subprocess.run([str(KERNEL), "run", str(cfg), "-o", str(fresh), "--quiet"], check=True, capture_output=True)
    assert out.read_bytes() == fresh.read_bytes()


def kernel_proves_checkpoints():
    """The kernel of docs/data-format.md section 4 (checkpoints that prove themselves; it also
    has `shearcell verify`)."""
    if not KERNEL.exists():
        return False
    return "verify" in subprocess.run([str(KERNEL), "--help"], capture_output=True, text=True).stdout


@pytest.mark.skipif(not kernel_proves_checkpoints(), reason="needs a kernel that checks its checkpoints")
def test_a_damaged_checkpoint_is_refused_and_the_run_starts_afresh(tmp_path):
    """A truncated checkpoint data file once resumed with zeroed coordinates; the kernel now
    refuses it (exit 4) and simulate.sh starts afresh: the result is the uninterrupted run's."""
    import hashlib
    work = prepared(tmp_path / "w", KERNEL)
    res = snakemake([*args(KERNEL), "--until", "run_config"], work)
    assert res.returncode == 0, res.stderr[-2000:]
    (cfg,) = work.glob("results/runs/*/config.json")
    out = cfg.with_name("run.h5")
    subprocess.run([str(KERNEL), "run", str(cfg), "-o", str(out), "--stop-at", "2.0", "--quiet"], capture_output=True)
    data = out.with_name("run.h5.ckpt.data")
    data.write_bytes(data.read_bytes()[: data.stat().st_size // 2])
    out.with_name("run.h5.ckpt.kernel").write_text(hashlib.sha256(KERNEL.read_bytes()).hexdigest() + "\n")
    res = snakemake(args(KERNEL), work)
    assert res.returncode == 0, res.stderr[-2000:]
    log = (work / "logs/simulate" / f"{cfg.parent.name}.log").read_text()
    assert "refused" in log and "exit 4" in log and "starting afresh" in log, log[-2000:]
    fresh = tmp_path / "fresh.h5"
    subprocess.run([str(KERNEL), "run", str(cfg), "-o", str(fresh), "--quiet"], check=True, capture_output=True)
    assert out.read_bytes() == fresh.read_bytes()
