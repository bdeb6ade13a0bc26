"""The smoke workflow through a real SLURM cluster (workflow/profiles/slurm, tools/slurm-local).

Brings up munged + slurmctld + slurmd on this machine (root; Debian's munge and slurm-wlm),
runs `snakemake all --profile workflow/profiles/slurm` on the smoke config, cancels one
simulation with scancel while it runs, and checks: the workflow finishes anyway (the profile
resubmits a lost job once), every job went through SLURM (each job id Snakemake got from sbatch
was allocated by slurmctld and launched by slurmd), the cancelled job ended CANCELLED and its
rule ran again, and every result file equals a local run's byte for byte. Shuts SLURM down.

About 15 minutes on the 2-core machine: marker `slurm`, deselected by default
(`-m slurm` runs it; docs/slurm.md).
"""
import hashlib
import os
import re
import shutil
import subprocess
import time
from pathlib import Path

import pytest
from conftest import ROOT, SNAKEMAKE, copy_workflow, snakemake

pytestmark = pytest.mark.slurm

SLURM_LOCAL = ROOT / "tools" / "slurm-local"
COMPARED = ["results/runs/*/run.h5", "results/runs/*/config.json", "results/reduced/*.nc", "results/studies/*.nc",
            "results/checks/bottom_stop/run.h5", "results/checks.json", "results/runs/*/run.xdmf"]


def digests(root):
    out = {}
    for pattern in COMPARED:
        for p in sorted(root.glob(pattern)):
            out[str(p.relative_to(root))] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def squeue(env):
    res = subprocess.run(["squeue", "-h", "-o", "%i|%j|%T|%M"], capture_output=True, text=True, env=env, timeout=30)
    return [line.split("|") for line in res.stdout.split("\n") if line.strip()]


def seconds(elapsed):
    parts = [int(x) for x in re.split("[-:]", elapsed)]
    total = 0
    for x in parts:
        total = 60 * total + x
    return total


def test_smoke_workflow_through_slurm(tmp_path):
    if os.geteuid() != 0:
        pytest.skip("needs root: slurmd starts the jobs as their owner")
    for tool in ("munged", "slurmctld", "slurmd", "sbatch"):
        if shutil.which(tool) is None:
            pytest.skip(f"{tool} not installed (slurm-wlm, munge: ./install.sh --tests)")
    built = ROOT / "build" / "bin" / "shearcell"
    if not built.exists():
        pytest.skip("build/bin/shearcell not built (./install.sh)")
    kernel = tmp_path / "bin" / "shearcell"     # one binary for both runs, safe from rebuilds
    kernel.parent.mkdir()
    shutil.copy2(built, kernel)
    common = ["--configfile", "config/smoke.yaml", "--config", f"kernel_bin={kernel}"]

    local = copy_workflow(tmp_path / "local")
    t0 = time.time()
    res = snakemake(["all", "--cores", "2", *common], local, timeout=3600)
    local_s = time.time() - t0
    assert res.returncode == 0, res.stderr[-4000:]

    cluster = tmp_path / "cluster"
    up = subprocess.run([str(SLURM_LOCAL), "up", str(cluster)], capture_output=True, text=True, timeout=180)
    assert up.returncode == 0, up.stdout + up.stderr
    env = {**os.environ, "SLURM_CONF": str(cluster / "etc" / "slurm.conf")}
    try:
        work = copy_workflow(tmp_path / "slurm")
        log_path = tmp_path / "snakemake-slurm.log"
        t0 = time.time()
        with open(log_path, "w") as log:
            proc = subprocess.Popen([SNAKEMAKE, "all", "--profile", "workflow/profiles/slurm", *common], cwd=work,
                                    env=env, stdout=log, stderr=subprocess.STDOUT)
            cancelled = None
            while proc.poll() is None:
                if time.time() - t0 > 3600:
                    proc.kill()
                    pytest.fail("the SLURM run took over an hour")
                if cancelled is None:
                    for job, name, state, elapsed in squeue(env):
                        if name == "shearcell-simulate" and state == "RUNNING" and seconds(elapsed) >= 3:
                            subprocess.run(["scancel", job], env=env, check=True, timeout=30)
                            cancelled = job
                            break
                time.sleep(1)
        slurm_s = time.time() - t0
        text = log_path.read_text()
        assert proc.returncode == 0, text[-6000:]
        assert cancelled is not None, "no simulation was seen running to cancel"

        # every job Snakemake ran went through SLURM: sbatch gave it an id, slurmctld allocated
        # it, slurmd launched it
        submitted = re.findall(r"Submitted job (\d+) with external jobid '(\d+)'", text)
        ids = [ext for _, ext in submitted]
        ctld = (cluster / "log" / "slurmctld.log").read_text()
        slurmd = (cluster / "log" / "slurmd.log").read_text()
        # the main scheduler logs "sched: Allocate JobId=N", the backfill scheduler (jobs that wait
        # for a free CPU) "sched/backfill: _start_job: Started JobId=N"
        allocated = set(re.findall(r"(?:sched: Allocate|sched/backfill: _start_job: Started) JobId=(\d+)", ctld))
        launched = set(re.findall(r"Launching batch job (\d+)", slurmd))
        assert len(ids) >= 60, f"only {len(ids)} jobs submitted"
        assert set(ids) <= allocated and set(ids) <= launched, sorted(set(ids) - (allocated & launched))
        # the cancelled job ended CANCELLED, and its Snakemake job was submitted once more
        show = subprocess.run(["scontrol", "show", "job", "-o", cancelled], capture_output=True, text=True, env=env)
        assert "JobState=CANCELLED" in show.stdout, show.stdout + show.stderr
        sm_job = next(j for j, ext in submitted if ext == cancelled)
        assert [j for j, _ in submitted].count(sm_job) == 2, f"snakemake job {sm_job} was not resubmitted"
        # no job was run outside SLURM except the local rules (targets, configs, sidecars)
        rules = dict(re.findall(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", text, re.M))
        local_rules = {"all", "run_config", "checks_stop_config", "xdmf"}
        n_cluster = sum(int(n) for r, n in rules.items() if r not in local_rules and r != "total")
        assert len(set(j for j, _ in submitted)) == n_cluster, (rules, len(submitted))

        # and the results are a local run's, byte for byte
        a, b = digests(local), digests(work)
        assert len(a) >= 60 and a.keys() == b.keys(), sorted(set(a) ^ set(b))
        differ = [k for k in a if a[k] != b[k]]
        assert differ == [], differ
        print(f"local run {local_s:.0f} s; SLURM run {slurm_s:.0f} s, {len(ids)} sbatch jobs, "
              f"job {cancelled} cancelled and resubmitted; {len(a)} result files identical")
    finally:
        subprocess.run([str(SLURM_LOCAL), "down", str(cluster)], capture_output=True, text=True, timeout=180)
