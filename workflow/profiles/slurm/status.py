#!/usr/bin/python3
"""Snakemake --cluster-status script: print running, success or failed for a SLURM job id.

Asks `scontrol show job` first: slurmctld knows a job until MinJobAge after its end (300 s by
default), and this needs no accounting database; `sacct` is the fallback for older jobs and
needs slurmdbd. A job that neither knows is reported running (a fresh job can be missing
briefly) until it has been missing for SHEARCELL_SLURM_MISSING_S seconds (default 600), then
failed, so that a job purged unseen cannot hang the workflow. That clock is a file under
.snakemake/slurm-status/.
"""
import os
import subprocess
import sys
import time
from pathlib import Path

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "REQUEUE_HOLD",
           "REQUEUE_FED", "RESIZING", "STAGE_OUT", "SIGNALING", "RESV_DEL_HOLD", "POWER_UP_NODE"}
SUCCESS = {"COMPLETED"}
# everything else is a failure: FAILED, CANCELLED, TIMEOUT, NODE_FAIL, PREEMPTED, OUT_OF_MEMORY,
# BOOT_FAIL, DEADLINE, REVOKED, SPECIAL_EXIT
MISSING_DIR = Path(".snakemake/slurm-status")


def state_from_scontrol(job):
    try:
        out = subprocess.run(["scontrol", "show", "job", "-o", job], capture_output=True, text=True,
                             timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    for field in out.split():
        if field.startswith("JobState="):
            return field.split("=", 1)[1]
    return None


def state_from_sacct(job):
    try:
        res = subprocess.run(["sacct", "-j", job, "-X", "-n", "-P", "-o", "State"], capture_output=True,
                             text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    lines = [line.strip() for line in res.stdout.splitlines() if line.strip()] if res.returncode == 0 else []
    return lines[0].split()[0] if lines else None     # "CANCELLED by 0" -> CANCELLED


def missing_for(job):
    """Seconds since this job was first found missing (0 now, the first time)."""
    MISSING_DIR.mkdir(parents=True, exist_ok=True)
    mark = MISSING_DIR / job
    now = time.time()
    if not mark.exists():
        mark.write_text(f"{now}\n")
        return 0.0
    return now - float(mark.read_text())


def status(job):
    state = state_from_scontrol(job) or state_from_sacct(job)
    if state is None:
        limit = float(os.environ.get("SHEARCELL_SLURM_MISSING_S", "600"))
        return "failed" if missing_for(job) > limit else "running"
    (MISSING_DIR / job).unlink(missing_ok=True)
    if state in RUNNING:
        return "running"
    return "success" if state in SUCCESS else "failed"


if __name__ == "__main__":
    print(status(sys.argv[1]))
