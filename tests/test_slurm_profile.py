"""The SLURM profile's two scripts against stand-ins for sbatch, scontrol and sacct (seconds, no
cluster): what submit.py asks sbatch for, and how status.py reads a job's state. The real
cluster is tests/test_slurm.py (-m slurm)."""
import os
import subprocess
import sys
import textwrap

import pytest
import yaml
from conftest import ROOT

PROFILE = ROOT / "workflow" / "profiles" / "slurm"


def stub(bindir, name, body):
    p = bindir / name
    p.write_text("#!/bin/sh\n" + textwrap.dedent(body))
    p.chmod(0o755)


@pytest.fixture
def fake_slurm(tmp_path):
    bindir = tmp_path / "bin"
    bindir.mkdir()
    env = {**os.environ, "PATH": f"{bindir}:{os.environ['PATH']}"}
    return bindir, env


def test_submit_maps_the_resources_to_sbatch(tmp_path, fake_slurm):
    bindir, env = fake_slurm
    stub(bindir, "sbatch", f'echo "$@" > {tmp_path}/args\necho "4711;cluster"\n')
    script = tmp_path / "job.sh"
    script.write_text("#!/bin/sh\n")

    def submit(*extra, env=env):
        res = subprocess.run([sys.executable, str(PROFILE / "submit.py"), "--rule", "simulate", "--threads", "3",
                              "--mem-mb", "2000", "--runtime", "120", *extra, str(script)], cwd=tmp_path, env=env,
                             capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        return res.stdout.strip(), (tmp_path / "args").read_text().split()

    jobid, args = submit("--partition", "", "--account", "")
    assert jobid == "4711"
    assert args == ["--parsable", "--job-name=shearcell-simulate", "--cpus-per-task=3", "--mem=2000", "--time=120",
                    "--output=logs/slurm/simulate-%j.out", str(script)]
    assert (tmp_path / "logs" / "slurm").is_dir()
    _, args = submit("--partition", "long", "--account", "proj7",
                     env={**env, "SHEARCELL_SBATCH_ARGS": "--qos=short --constraint=avx2"})
    assert {"--partition=long", "--account=proj7", "--qos=short", "--constraint=avx2"} <= set(args)
    assert args[-1] == str(script)


def test_submit_reports_an_sbatch_refusal(tmp_path, fake_slurm):
    bindir, env = fake_slurm
    stub(bindir, "sbatch", 'echo "sbatch: error: invalid partition specified: nope" >&2\nexit 1\n')
    res = subprocess.run([sys.executable, str(PROFILE / "submit.py"), "--rule", "figure", "--threads", "1",
                          "--mem-mb", "100", "--runtime", "5", "--partition", "nope", "job.sh"], cwd=tmp_path,
                         env=env, capture_output=True, text=True)
    assert res.returncode == 1 and "invalid partition" in res.stderr and res.stdout == ""


@pytest.mark.parametrize("state,expect", [
    ("PENDING", "running"), ("RUNNING", "running"), ("COMPLETING", "running"), ("REQUEUED", "running"),
    ("COMPLETED", "success"), ("FAILED", "failed"), ("CANCELLED", "failed"), ("TIMEOUT", "failed"),
    ("OUT_OF_MEMORY", "failed"), ("NODE_FAIL", "failed"), ("PREEMPTED", "failed"),
])
def test_status_from_scontrol(tmp_path, fake_slurm, state, expect):
    bindir, env = fake_slurm
    stub(bindir, "scontrol", f'echo "JobId=$4 JobName=shearcell-simulate JobState={state} Reason=None"\n')
    stub(bindir, "sacct", "exit 1\n")
    res = subprocess.run([sys.executable, str(PROFILE / "status.py"), "42"], cwd=tmp_path, env=env,
                         capture_output=True, text=True)
    assert res.stdout.strip() == expect, res.stderr


def test_status_falls_back_to_sacct_then_gives_a_missing_job_up(tmp_path, fake_slurm):
    bindir, env = fake_slurm
    stub(bindir, "scontrol", 'echo "slurm_load_jobs error: Invalid job id specified" >&2\nexit 1\n')
    stub(bindir, "sacct", 'echo "CANCELLED by 0"\n')

    def status(**extra):
        res = subprocess.run([sys.executable, str(PROFILE / "status.py"), "42"], cwd=tmp_path,
                             env={**env, **extra}, capture_output=True, text=True)
        return res.stdout.strip()

    assert status() == "failed"                       # sacct knows it: cancelled
    stub(bindir, "sacct", 'echo "COMPLETED"\n')
    assert status() == "success"
    stub(bindir, "sacct", "exit 1\n")                 # no slurmdbd, and slurmctld forgot the job
    assert status() == "running"                      # a job can be briefly unknown at first
    assert status(SHEARCELL_SLURM_MISSING_S="0") == "failed"   # but not for ever
    assert (tmp_path / ".snakemake" / "slurm-status" / "42").exists()


def test_profile_passes_partition_and_account_from_its_settings():
    cfg = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert "{resources.slurm_partition}" in cfg["cluster"] and "{resources.slurm_account}" in cfg["cluster"]
    assert any(r.startswith("slurm_partition=") for r in cfg["default-resources"])
    assert any(r.startswith("slurm_account=") for r in cfg["default-resources"])
    assert cfg["cluster-status"].endswith("status.py") and cfg["restart-times"] >= 1
