#!/usr/bin/python3
"""Snakemake --cluster-status script: print running, success or failed for a SLURM job id.

scontrol knows a job while slurmctld remembers it (MinJobAge, 300 s by default); sacct is the
fallback for older jobs and needs slurmdbd. A job neither knows is reported running once more
rather than failed, since a fresh job can briefly be missing from both.
"""
import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "RESIZING", "STAGE_OUT"}
SUCCESS = {"COMPLETED"}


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
        out = subprocess.run(["sacct", "-j", job, "-X", "-n", "-P", "-o", "State"], capture_output=True,
                             text=True, timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    lines = [l.strip() for l in out.splitlines() if l.strip()]
    return lines[0].split()[0] if lines else None


def main(job):
    state = state_from_scontrol(job) or state_from_sacct(job)
    if state is None or state in RUNNING:
        return "running"
    return "success" if state in SUCCESS else "failed"


if __name__ == "__main__":
    print(main(sys.argv[1]))
