#!/usr/bin/python3
"""Snakemake --cluster submit command: one rule's job -> `sbatch --parsable`, printing the job id.

The profile (config.yaml) calls it with the job's resources; Snakemake appends the job script:

    submit.py --rule R --threads T --mem-mb M --runtime MIN --partition P --account A JOBSCRIPT

threads -> --cpus-per-task, mem_mb -> --mem (MB), runtime (minutes) -> --time; partition and
account (the profile's default-resources slurm_partition and slurm_account, the names the
native --slurm executor reads too; per rule: --set-resources simulate:slurm_partition=long)
are left out when empty, so the cluster's defaults apply. SHEARCELL_SBATCH_ARGS adds options
(e.g. "--qos=short --constraint=avx2"). The job's stdout and stderr go to
logs/slurm/<rule>-<jobid>.out.
"""
import argparse
import os
import shlex
import subprocess
import sys
from pathlib import Path


def sbatch_command(a):
    cmd = ["sbatch", "--parsable", f"--job-name=shearcell-{a.rule}", f"--cpus-per-task={a.threads}",
           f"--mem={a.mem_mb}", f"--time={a.runtime}", f"--output=logs/slurm/{a.rule}-%j.out"]
    for flag, value in (("--partition", a.partition), ("--account", a.account)):
        if value and value not in ("None", "none"):
            cmd.append(f"{flag}={value}")
    cmd += shlex.split(os.environ.get("SHEARCELL_SBATCH_ARGS", ""))
    return cmd + [a.jobscript]


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--rule", required=True)
    p.add_argument("--threads", type=int, required=True)
    p.add_argument("--mem-mb", type=int, required=True)
    p.add_argument("--runtime", type=int, required=True, help="minutes")
    p.add_argument("--partition", default="")
    p.add_argument("--account", default="")
    p.add_argument("jobscript")
    a = p.parse_args(argv)
    Path("logs/slurm").mkdir(parents=True, exist_ok=True)
    cmd = sbatch_command(a)
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        print(f"submit.py: {shlex.join(cmd)} failed ({res.returncode}): {res.stderr.strip()}", file=sys.stderr)
        return res.returncode
    # --parsable prints "jobid" or "jobid;cluster"
    print(res.stdout.strip().split(";")[0])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
